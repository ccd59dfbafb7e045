#pragma once
#include <memory>

#include "Boundary.h"
#include "GearIntegrator.h"
#include "ContactLaw.h"
#include "NeighborList.h"
#include "Particles.h"
#include "SceneDef.h"

namespace hopperlab {

// What the engine needs to step: the box (periodic in y), the walls, the
// contact law, gravity and the time step. Everything has a valid default so
// a test can fill in only what it is about.
struct WorldDef {
    double boxWidth = 12.0;
    double periodY = 32.0;
    double gravityX = 0.0;  // m/s^2; a test tilts gravity instead of a wall
    double gravityY = -10.0;
    ContactDef contact;
    double dt = 1e-5;
    RefillMode refill = RefillMode::Keep;
    Integrator integrator = Integrator::VelocityVerlet;
    // Verlet skin as a fraction of the largest radius: wider means fewer
    // rebuilds but more candidates per step (measured in the benchmark).
    double skinOverRadius = 0.4;
    // Renumber the discs in cell order (SpatialOrder.h) at every this many
    // neighbour rebuilds, when there are at least sortMinParticles of them
    // (0: never). Below that count every per-disc array fits in cache and
    // renumbering only costs; the identity of a disc is Particles::id.
    int sortEveryRebuilds = 20;
    int sortMinParticles = 1000;
};

// The contacts closed at this moment (overlap > 0) among the candidates:
// the force work of a step grows with these, not with the disc count alone,
// so a cost per particle-step is only comparable at the same coordination.
struct ContactCensus {
    int discs = 0;
    int candidatePairs = 0, touchingPairs = 0;
    int wallCandidates = 0, touchingWalls = 0;  // segments, corners and the obstacle
    // Mean closed contacts per disc (the coordination number Z): a pair
    // counts for both its discs, a wall contact for its one.
    double perDisc() const { return discs ? (2.0 * touchingPairs + touchingWalls) / discs : 0.0; }
};

// The particle state, the fixed boundary and the step loop. The default
// integrator is velocity Verlet in the half-kick form of LAMMPS's fix
// nve/sphere, so the damping and the tangential spring see the half-step
// velocity, as in LAMMPS:
//
//   v += F dt / 2m ; w += T dt / 2I ; x += v dt ; refill ; F, T = forces(x, v, w) ;
//   v += F dt / 2m ; w += T dt / 2I
//
// With Integrator::Gear5 the first line is Gear's predictor and the last
// its corrector (GearIntegrator.h); refilling, neighbours and forces are the same.
class World {
public:
    World(const WorldDef& def, Boundary boundary, Particles particles);
    ~World();
    World(World&&) = default;

    void step();
    void run(long long steps) {
        for (long long s = 0; s < steps; ++s) step();
    }

    const Particles& particles() const { return particles_; }
    // Direct access for tests and initial conditions; call resetForces()
    // after changing positions or velocities by hand.
    Particles& mutableParticles() { return particles_; }
    void resetForces();
    // Recomputes the forces at the present state without stepping (the
    // tangential springs advance by one dt): for benchmarks of the force stage.
    void evaluateForces() { computeForces(); }

    const Boundary& boundary() const { return boundary_; }
    const WorldDef& def() const { return def_; }
    const NeighborList& neighbors() const { return neighbors_; }
    double time() const { return double(steps_) * def_.dt; }
    long long steps() const { return steps_; }

    // Per disc, in the engine's order: the net periods its centre has crossed
    // in y (a refill through y = 0 counts -1), so its unwrapped height is
    // y + wraps * Ly (H5MD's `image`).
    const std::vector<double>& wraps() const { return wraps_; }
    // Net number of downward crossings of y = 0 (each one a refill); an
    // upward crossing of y = Ly counts -1, so this is the net flux.
    long long refills() const { return refills_; }
    // Largest overlap / radius seen in the last force evaluation.
    double maxOverlapFraction() const { return maxOverlapFraction_; }

    double kineticEnergy() const;
    double potentialEnergy() const;  // gravity only, relative to y = 0 of the unwrapped motion
    // Elastic energy stored in the normal springs (1/2 kn delta^2) and the
    // tangential springs (1/2 kt xi^2) of the contacts now closed.
    double contactEnergy() const;
    ContactCensus census() const;

private:
    // Calls pair(k, overlap) for each closed disc pair k and
    // feature(list, k, overlap) for each closed wall, corner or obstacle entry.
    template <class PairVisit, class FeatureVisit>
    void forEachClosedContact(PairVisit pair, FeatureVisit feature) const;
    void computeForces();
    void halfKick();
    // The first half-kick, the drift and the refill in one pass over the
    // discs (velocity Verlet); returns the largest displacement of this step.
    double kickDriftRefill();
    void refill();
    void rebuildNeighbors();
    void sortSpatially();

    WorldDef def_;
    Boundary boundary_;
    Particles particles_;
    HookeHistoryLaw law_;      // between discs
    HookeHistoryLaw wallLaw_;  // between a disc and the walls, corners and obstacle
    bool rotates_;             // either law has friction: torques, spins and springs are kept
    NeighborList neighbors_;
    std::unique_ptr<GearIntegrator> gear_;
    long long steps_ = 0;
    long long refills_ = 0;
    std::vector<double> wraps_;  // per-particle net periods crossed, for potential energy
    double maxOverlapFraction_ = 0.0;
    double travelBound_ = 0.0;  // sum of each step's largest displacement since the last build
    int rebuildsSinceSort_ = 0;
};

}  // namespace hopperlab
