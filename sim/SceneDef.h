#pragma once
#include <cstdint>
#include <optional>

// The physical description of one scene and of one sample's run, as plain
// structs whose defaults are the published study's values (sim/README.md).
// The experiment loader fills these in from YAML and validates them; the
// engine takes them as given.
namespace hopperlab {

struct ObstacleDef {
    double diameter = 2.0;  // D, m
    double height = 3.0;    // H: centre height above the neck, m
};

struct HopperDef {
    double boxWidth = 12.0;   // Lx, m
    double boxHeight = 32.0;  // Ly, m (the y-period)
    double neckWidth = 2.0;   // W, m
    double angleDeg = 30.0;   // theta, from the vertical
    // r_w, m: every wall is a capsule of this radius around its core segment
    // (the walls of a spheropolygon DEM). The neck width W and the hopper
    // angle describe the core lines; the clear neck is W - 2 r_w.
    double wallThickness = 0.0;
    std::optional<ObstacleDef> obstacle = ObstacleDef{};
};

struct ParticleDef {
    int count = 414;
    double diameter = 0.317;  // d, m (mean diameter when polydisperse)
    double mass = 7.89;       // kg, for a disc of diameter d
    // Diameters are drawn uniformly from d*(1 +- polydispersity); mass scales
    // with area so the material density stays that of the mean disc.
    double polydispersity = 0.0;
};

// Which mass multiplies the damping rates in a disc-disc dashpot.
enum class DampingMass {
    Effective,  // m_eff = m_i m_j / (m_i + m_j), as LAMMPS gran/hooke/history
    Particle,   // the disc's own mass: (m_i + m_j) / 2, so the pair forces stay
                // equal and opposite; = m for equal discs, twice m_eff
};

// Linear spring-dashpot normal force plus Cundall-Strack tangential spring
// with Coulomb cap: LAMMPS gran/hooke/history with the same symbols.
struct ContactDef {
    double kn = 1e8;          // N/m
    double ktOverKn = 0.1;    // kt = ktOverKn * kn
    double friction = 0.2;    // mu, between discs (and with the walls unless wallFriction is set)
    double gammaN = 800.0;    // 1/s, normal damping rate
    double gammaT = 80.0;     // 1/s, tangential damping rate
    // mu between a disc and a wall, corner or the obstacle; unset: friction.
    std::optional<double> wallFriction;
    DampingMass dampingMass = DampingMass::Effective;

    double wallFrictionValue() const { return wallFriction.value_or(friction); }
};

enum class RefillMode {
    Keep,  // a refilled particle re-enters at the top with its velocity
    Rest,  // ... or at rest (the other reading of the published text)
};

struct SceneDef {
    HopperDef hopper;
    ParticleDef particles;
    ContactDef contact;
    double gravity = 10.0;  // m/s^2, pointing to -y
    RefillMode refill = RefillMode::Keep;
};

enum class Integrator {
    VelocityVerlet,  // second order, symplectic without damping; one force call per step
    Gear5,           // Gear's fifth-order predictor-corrector (Allen & Tildesley 1987, app. E)
};

struct BandDef {
    double halfHeight = 0.05;  // the band is |y - y0| <= halfHeight, |x - Lx/2| <= W/2
    int snapshots = 800;       // evenly spaced over the measured window
};

struct RunDef {
    double duration = 60.0;   // s, simulated, per sample
    double warmup = 5.0;      // s, not measured
    double dt = 0.0;          // s; 0 means auto: dtFraction * t_c
    double dtFraction = 0.02; // auto dt = t_c / 50
    int samples = 32;
    std::uint64_t seed = 1;
    BandDef band;
    Integrator integrator = Integrator::VelocityVerlet;
};

}  // namespace hopperlab
