#pragma once
#include "Boundary.h"
#include "SceneDef.h"

namespace hopperlab {

// The hourglass of sim/README.md, "Geometry": four straight walls through the neck
// edges (Lx/2 +- W/2, y0) at angle theta from the vertical, running until
// they meet the side walls x = 0 and x = Lx, which continue through the
// periodic top/bottom edge. With a steep hopper the walls reach y = 0 and
// y = Ly first and meet their own periodic images there.
class Hopper {
public:
    explicit Hopper(const HopperDef& def);

    const HopperDef& def() const { return def_; }
    const Boundary& boundary() const { return boundary_; }

    double neckHeight() const { return 0.5 * def_.boxHeight; }  // y0
    double centreX() const { return 0.5 * def_.boxWidth; }
    double tanAngle() const { return tanAngle_; }

    // Half-width of the interior at height y (y taken modulo the period).
    double halfWidthAt(double y) const;
    // Is p inside the hopper and outside the obstacle, with a clearance
    // `margin` from every wall's surface (margin 0: the interior itself)?
    bool inside(Vec2 p, double margin = 0.0) const;
    bool insideObstacle(Vec2 p, double margin = 0.0) const;

    // Nominal aperture A: the smallest gap between the obstacle's surface and
    // the core line of any wall (sim/README.md, "Geometry"); without an
    // obstacle, the neck width W. This is the A of A/d.
    double aperture() const;
    // Clear aperture: the same gap to the walls' surface, A - r_w (W - 2 r_w
    // without an obstacle); equal to A for thin walls.
    double clearAperture() const;

private:
    HopperDef def_;
    double tanAngle_;
    Boundary boundary_;
};

}  // namespace hopperlab
