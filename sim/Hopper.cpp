#include "Hopper.h"

#include <algorithm>
#include <cmath>

namespace hopperlab {

namespace {

Vec2 unit(Vec2 v) { return (1.0 / norm(v)) * v; }

// One side of the hourglass. `side` is -1 for the left wall, +1 for the right.
void addSide(const HopperDef& def, double tanTheta, int side, Boundary& out) {
    const double Lx = def.boxWidth, Ly = def.boxHeight, y0 = 0.5 * Ly;
    const double cx = 0.5 * Lx;
    const Vec2 neckEdge{cx + side * 0.5 * def.neckWidth, y0};
    const double run = 0.5 * (Lx - def.neckWidth);  // neck edge to side wall
    const double rise = run / tanTheta;              // height at which they meet
    const double sideX = side < 0 ? 0.0 : Lx;

    Vec2 upperEnd, lowerEnd;
    if (rise < 0.5 * Ly) {
        upperEnd = {sideX, y0 + rise};
        lowerEnd = {sideX, y0 - rise};
        // The side wall runs up from the upper hopper wall, through y = Ly,
        // down to the lower hopper wall: one straight segment in unwrapped y.
        out.segments.push_back({upperEnd, {sideX, lowerEnd.y + Ly}});
    } else {
        const double x = neckEdge.x + side * 0.5 * Ly * tanTheta;
        upperEnd = {x, Ly};
        lowerEnd = {x, 0.0};
    }
    out.segments.push_back({neckEdge, upperEnd});
    out.segments.push_back({lowerEnd, neckEdge});
    out.corners.push_back({neckEdge, unit(upperEnd - neckEdge), unit(lowerEnd - neckEdge)});
}

}  // namespace

Hopper::Hopper(const HopperDef& def)
    : def_(def), tanAngle_(std::tan(def.angleDeg * M_PI / 180.0)) {
    addSide(def_, tanAngle_, -1, boundary_);
    addSide(def_, tanAngle_, +1, boundary_);
    for (WallSegment& s : boundary_.segments) s.radius = def_.wallThickness;
    for (WallCorner& c : boundary_.corners) c.radius = def_.wallThickness;
    if (def_.obstacle) {
        boundary_.obstacle = ObstacleDisc{{centreX(), neckHeight() + def_.obstacle->height},
                                          0.5 * def_.obstacle->diameter};
    }
}

double Hopper::halfWidthAt(double y) const {
    const double Ly = def_.boxHeight;
    y = y - Ly * std::floor(y / Ly);
    const double h = 0.5 * def_.neckWidth + std::fabs(y - neckHeight()) * tanAngle_;
    return std::min(h, 0.5 * def_.boxWidth);
}

bool Hopper::inside(Vec2 p, double margin) const {
    if (std::fabs(p.x - centreX()) > halfWidthAt(p.y)) return false;
    if (insideObstacle(p, margin)) return false;
    if (margin <= 0.0 && def_.wallThickness <= 0.0) return true;
    const double Ly = def_.boxHeight;
    for (double shift : {0.0, Ly, -Ly})
        if (distanceToWalls({p.x, p.y + shift}, boundary_) < margin) return false;
    return true;
}

bool Hopper::insideObstacle(Vec2 p, double margin) const {
    if (!boundary_.obstacle) return false;
    return norm(p - boundary_.obstacle->centre) < boundary_.obstacle->radius + margin;
}

double Hopper::aperture() const {
    if (!boundary_.obstacle) return def_.neckWidth;
    const ObstacleDisc& o = *boundary_.obstacle;
    // Every wall has the same radius, so the nearest core is the nearest surface.
    return distanceToWalls(o.centre, boundary_) + def_.wallThickness - o.radius;
}

double Hopper::clearAperture() const {
    if (!boundary_.obstacle) return def_.neckWidth - 2.0 * def_.wallThickness;
    return aperture() - def_.wallThickness;
}

}  // namespace hopperlab
