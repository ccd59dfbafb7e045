#pragma once
#include <cmath>

#include "Boundary.h"

namespace hopperlab {

// Where a disc of radius r centred at c touches a fixed feature: the unit
// normal n from the feature into the disc and the overlap. One definition
// serves the force loops and the energy bookkeeping.
struct FeatureTouch {
    double nx = 0.0, ny = 0.0, overlap = 0.0;
    bool touching = false;
};

inline FeatureTouch touchFromOffset(double ux, double uy, double reach) {
    const double d2 = ux * ux + uy * uy;
    if (d2 >= reach * reach) return {};
    const double d = std::sqrt(d2);
    return {ux / d, uy / d, reach - d, true};
}

// A segment acts only where the centre projects inside it; past either end
// the disc belongs to a corner or to the next segment. A thick wall reaches
// r + its radius from the core line; the overlap is that of the surfaces.
inline FeatureTouch touchSegment(Vec2 c, double r, const WallSegment& s) {
    const SegmentProjection proj = projectOnSegment(c, s);
    if (proj.t < 0.0 || proj.t > 1.0) return {};
    return touchFromOffset(c.x - proj.closest.x, c.y - proj.closest.y, r + s.radius);
}

// Only the wedge beyond both of its segments belongs to a corner; a thick
// corner is the quarter of a disc of the walls' radius that joins their
// surfaces, so the surface has no kink and no gap.
inline FeatureTouch touchCorner(Vec2 c, double r, const WallCorner& corner) {
    const Vec2 u = c - corner.point;
    if (dot(u, corner.edge1) > 0.0 || dot(u, corner.edge2) > 0.0) return {};
    return touchFromOffset(u.x, u.y, r + corner.radius);
}

inline FeatureTouch touchObstacle(Vec2 c, double r, const ObstacleDisc& o) {
    return touchFromOffset(c.x - o.centre.x, c.y - o.centre.y, r + o.radius);
}

}  // namespace hopperlab
