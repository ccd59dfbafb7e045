#include "Boundary.h"

#include <algorithm>
#include <limits>

namespace hopperlab {

SegmentProjection projectOnSegment(Vec2 p, const WallSegment& s) {
    const Vec2 ab = s.b - s.a;
    const double t = dot(p - s.a, ab) / dot(ab, ab);
    const double tc = std::clamp(t, 0.0, 1.0);
    return {s.a + tc * ab, t};
}

double distanceToWalls(Vec2 p, const Boundary& boundary) {
    double best = std::numeric_limits<double>::infinity();
    for (const WallSegment& s : boundary.segments)
        best = std::min(best, norm(p - projectOnSegment(p, s).closest));
    for (const WallCorner& c : boundary.corners) best = std::min(best, norm(p - c.point));
    return best;
}

}  // namespace hopperlab
