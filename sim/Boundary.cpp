#include "Boundary.h"

#include <algorithm>
#include <limits>

namespace hopperlab {

double distanceToWalls(Vec2 p, const Boundary& boundary) {
    double best = std::numeric_limits<double>::infinity();
    for (const WallSegment& s : boundary.segments)
        best = std::min(best, norm(p - projectOnSegment(p, s).closest) - s.radius);
    for (const WallCorner& c : boundary.corners) best = std::min(best, norm(p - c.point) - c.radius);
    return best;
}

}  // namespace hopperlab
