#pragma once
#include <algorithm>
#include <optional>
#include <vector>

#include "Vec2.h"

namespace hopperlab {

// The fixed geometry a disc can touch. Every feature is stored once, in
// "unwrapped" coordinates: a wall that crosses the periodic top/bottom edge
// is one segment that extends past y = Ly, and the neighbour search looks at
// it through the y-images of each disc.
//
// A wall is split into open segments and convex corners so that a disc near
// the point where two walls meet feels exactly one contact: a segment acts
// only where the disc centre projects inside it, a corner only where the
// centre lies in the wedge beyond both its segments. Concave corners (the
// hopper meeting a side wall, as seen from inside) need no corner feature,
// because there the two segments already cover every interior point.
//
// A wall may have a thickness: it is then the capsule of radius `radius`
// around its core segment, and a corner is rounded with the same radius, so a
// disc of radius r touches it where its centre comes within r + radius of the
// core (the walls of a spheropolygon DEM).
struct WallSegment {
    Vec2 a;
    Vec2 b;
    double radius = 0.0;
};

struct WallCorner {
    Vec2 point;
    Vec2 edge1;  // unit vectors from the corner along its two segments
    Vec2 edge2;
    double radius = 0.0;
};

struct ObstacleDisc {
    Vec2 centre;
    double radius = 0.0;
};

struct Boundary {
    std::vector<WallSegment> segments;
    std::vector<WallCorner> corners;
    std::optional<ObstacleDisc> obstacle;

    int featureCount() const {
        return int(segments.size() + corners.size() + (obstacle ? 1 : 0));
    }
};

// The closest point to p on segment [a, b] and the projection parameter
// (0 at a, 1 at b) before clamping.
struct SegmentProjection {
    Vec2 closest;
    double t = 0.0;
};
// Inline: the wall loops and the rebuild call it for every candidate.
inline SegmentProjection projectOnSegment(Vec2 p, const WallSegment& s) {
    const Vec2 ab = s.b - s.a;
    const double t = dot(p - s.a, ab) / dot(ab, ab);
    const double tc = std::clamp(t, 0.0, 1.0);
    return {s.a + tc * ab, t};
}

// Distance from p to the nearest point of the walls' surface (their core
// segments and corners, less their radius; negative inside a thick wall).
double distanceToWalls(Vec2 p, const Boundary& boundary);

}  // namespace hopperlab
