#pragma once
#include <vector>

#include "Particles.h"

namespace hopperlab {

// Gear's five-value predictor-corrector for x'' = F/m (and w' = T/I), in the
// scaled form of Allen & Tildesley, "Computer Simulation of Liquids" (1987),
// appendix E: r0 = x, r1 = dt x', r2 = dt^2/2 x'', r3 = dt^3/6 x''',
// r4 = dt^4/24 x''''. The predictor is the Taylor (Pascal-triangle) step; one
// force evaluation at the predicted state gives the correction
// D = dt^2/2 a - r2p, applied with c = (19/120, 3/4, 1, 1/2, 1/12).
//
// It is the classic higher-order DEM integrator (Cundall-era codes, many
// LIGGGHTS-era comparisons): fifth order for smooth forces, but contact
// forces switch on and off between steps, which is what the
// error-against-cost study measures. Positions and velocities live in
// Particles (r0 and r1/dt); this object keeps the higher derivatives.
class GearIntegrator {
public:
    // Starts from the forces already in `p` (r2 = dt^2/2 F/m, r3 = r4 = 0).
    GearIntegrator(const Particles& p, double dt);

    // Moves positions and velocities to their predicted values.
    void predict(Particles& p);
    // Corrects them with the forces computed at the predicted state.
    void correct(Particles& p);
    // A disc refilled at rest restarts with no history of acceleration.
    void restart(const Particles& p, int i);
    // The discs were renumbered: the new disc k is the old disc order[k].
    void permute(const std::vector<int>& order);

private:
    double dt_;
    // Higher scaled derivatives of x, y and the rotation angle.
    std::vector<double> x2_, x3_, x4_, y2_, y3_, y4_, a2_, a3_, a4_;
};

}  // namespace hopperlab
