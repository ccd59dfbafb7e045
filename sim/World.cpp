#include "World.h"

#include <algorithm>
#include <cmath>

#include "ContactForces.h"
#include "ContactGeometry.h"
#include "SpatialOrder.h"

namespace hopperlab {

namespace {
double largestRadius(const Particles& p) {
    double r = 0.0;
    for (double ri : p.radius) r = std::max(r, ri);
    return r;
}
}  // namespace

World::World(const WorldDef& def, Boundary boundary, Particles particles)
    : def_(def),
      boundary_(std::move(boundary)),
      particles_(std::move(particles)),
      law_(HookeHistoryLaw::fromDef(def.contact)),
      wallLaw_(HookeHistoryLaw::wallFromDef(def.contact)),
      rotates_(law_.friction || wallLaw_.friction),
      neighbors_(def.boxWidth, def.periodY, def.skinOverRadius * largestRadius(particles_)),
      wraps_(particles_.size(), 0.0) {
    resetForces();
}

World::~World() = default;

void World::resetForces() {
    rebuildNeighbors();
    computeForces();
    if (def_.integrator == Integrator::Gear5) gear_ = std::make_unique<GearIntegrator>(particles_, def_.dt);
}

void World::computeForces() {
    Particles& p = particles_;
    const int n = p.size();
    for (int i = 0; i < n; ++i) {
        p.fx[i] = p.mass[i] * def_.gravityX;
        p.fy[i] = p.mass[i] * def_.gravityY;
    }
    if (rotates_) std::fill(p.torque.begin(), p.torque.end(), 0.0);
    double worst = addPairForces(p, neighbors_.pairs, law_, def_.periodY, def_.dt);
    worst = std::max(worst, addSegmentForces(p, neighbors_.segments, boundary_, wallLaw_, def_.dt));
    worst = std::max(worst, addCornerForces(p, neighbors_.corners, boundary_, wallLaw_, def_.dt));
    worst = std::max(worst, addObstacleForces(p, neighbors_.obstacle, boundary_, wallLaw_, def_.dt));
    maxOverlapFraction_ = worst;
}

void World::halfKick() {
    Particles& p = particles_;
    const int n = p.size();
    const double h = 0.5 * def_.dt;
    double* __restrict vx = p.vx.data();
    double* __restrict vy = p.vy.data();
    const double* __restrict fx = p.fx.data();
    const double* __restrict fy = p.fy.data();
    const double* __restrict invMass = p.invMass.data();
    if (rotates_) {
        double* __restrict omega = p.omega.data();
        const double* __restrict torque = p.torque.data();
        const double* __restrict invInertia = p.invInertia.data();
#pragma omp simd
        for (int i = 0; i < n; ++i) {
            vx[i] += h * fx[i] * invMass[i];
            vy[i] += h * fy[i] * invMass[i];
            omega[i] += h * torque[i] * invInertia[i];
        }
    } else {
        for (int i = 0; i < n; ++i) {
            vx[i] += h * fx[i] * invMass[i];
            vy[i] += h * fy[i] * invMass[i];
        }
    }
}

double World::kickDriftRefill() {
    Particles& p = particles_;
    const int n = p.size();
    const double dt = def_.dt, h = 0.5 * dt;
    double* __restrict x = p.x.data();
    double* __restrict y = p.y.data();
    double* __restrict vx = p.vx.data();
    double* __restrict vy = p.vy.data();
    const double* __restrict fx = p.fx.data();
    const double* __restrict fy = p.fy.data();
    const double* __restrict invMass = p.invMass.data();
    const double Ly = def_.periodY;
    double fastest2 = 0.0, lowest = Ly, highest = 0.0;
#pragma omp simd reduction(max : fastest2, highest) reduction(min : lowest)
    for (int i = 0; i < n; ++i) {
        vx[i] += h * fx[i] * invMass[i];
        vy[i] += h * fy[i] * invMass[i];
        x[i] += dt * vx[i];
        y[i] += dt * vy[i];
        fastest2 = std::max(fastest2, vx[i] * vx[i] + vy[i] * vy[i]);
        lowest = std::min(lowest, y[i]);
        highest = std::max(highest, y[i]);
    }
    if (rotates_) {
        double* __restrict omega = p.omega.data();
        const double* __restrict torque = p.torque.data();
        const double* __restrict invInertia = p.invInertia.data();
        for (int i = 0; i < n; ++i) omega[i] += h * torque[i] * invInertia[i];
    }
    // Few steps move a centre across y = 0 or Ly: only those pay for the refill pass.
    if (lowest < 0.0 || highest >= Ly) refill();
    return std::sqrt(fastest2) * dt;
}

// Refilling (sim/README.md, "Refilling"): a centre leaving through y = 0 re-enters at
// y + Ly, with its velocity or at rest; each crossing is one refill.
void World::refill() {
    Particles& p = particles_;
    const int n = p.size();
    const double Ly = def_.periodY;
    for (int i = 0; i < n; ++i) {
        if (p.y[i] >= 0.0 && p.y[i] < Ly) [[likely]]
            continue;
        if (p.y[i] < 0.0) {
            p.y[i] += Ly;
            // -1e-17 + Ly rounds to Ly, which would wrap straight back.
            if (p.y[i] >= Ly) p.y[i] = std::nextafter(Ly, 0.0);
            ++refills_;
            wraps_[i] -= 1.0;
            if (def_.refill == RefillMode::Rest) {
                p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
                if (gear_) gear_->restart(p, i);
            }
        } else {
            p.y[i] -= Ly;
            --refills_;
            wraps_[i] += 1.0;
        }
    }
}

void World::rebuildNeighbors() {
    const bool sortNow = def_.sortEveryRebuilds > 0 && particles_.size() >= def_.sortMinParticles &&
                         rebuildsSinceSort_ % def_.sortEveryRebuilds == 0;
    if (sortNow) sortSpatially();
    ++rebuildsSinceSort_;
    neighbors_.rebuild(particles_, boundary_, rotates_);
    travelBound_ = 0.0;
}

// Renumbers every per-disc array, and the contact lists that name discs, in
// cell order; the physics is unchanged (only the order of force sums).
void World::sortSpatially() {
    const std::vector<int> order =
        cellOrder(particles_, def_.boxWidth, def_.periodY, neighbors_.cellSize(particles_));
    particles_.permute(order);
    applyOrder(wraps_, order);
    if (gear_) gear_->permute(order);
    neighbors_.renumber(inverseOrder(order));
}

void World::step() {
    bool rebuild = false;
    if (gear_) {
        gear_->predict(particles_);
        rebuild = neighbors_.needsRebuild(particles_);
        refill();
    } else {
        // No disc has moved farther since the last build than the sum of
        // each step's fastest displacement: when that bound stays under
        // half the skin, the exact per-disc check (a pass over every disc,
        // 11% of a step) can be skipped.
        travelBound_ += kickDriftRefill();
        rebuild = travelBound_ > 0.5 * neighbors_.skin() && neighbors_.needsRebuild(particles_);
    }
    if (rebuild) rebuildNeighbors();
    computeForces();
    if (gear_)
        gear_->correct(particles_);
    else
        halfKick();
    ++steps_;
}

double World::kineticEnergy() const {
    const Particles& p = particles_;
    double e = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
        e += 0.5 * p.omega[i] * p.omega[i] / p.invInertia[i];
    }
    return e;
}

double World::potentialEnergy() const {
    const Particles& p = particles_;
    double e = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        const double x = p.x[i], y = p.y[i] + wraps_[i] * def_.periodY;
        e -= p.mass[i] * (def_.gravityX * x + def_.gravityY * y);
    }
    return e;
}

template <class PairVisit, class FeatureVisit>
void World::forEachClosedContact(PairVisit pair, FeatureVisit feature) const {
    const Particles& p = particles_;
    const PairContacts& pc = neighbors_.pairs;
    for (int k = 0; k < pc.size(); ++k) {
        const int i = pc.first[k], j = pc.second[k];
        const double dx = p.x[i] - p.x[j];
        const double dy = minimumImage(p.y[i] - p.y[j], def_.periodY);
        const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
        if (overlap > 0.0) pair(k, overlap);
    }
    auto features = [&](const FeatureContacts& c, const auto* shapes, auto touch) {
        for (int k = 0; k < c.size(); ++k) {
            const int i = c.particle[k];
            const FeatureTouch t = touch(Vec2{p.x[i], p.y[i] + c.shiftY[k]}, p.radius[i], shapes[c.feature[k]]);
            if (t.touching) feature(c, k, t.overlap);
        }
    };
    features(neighbors_.segments, boundary_.segments.data(), touchSegment);
    features(neighbors_.corners, boundary_.corners.data(), touchCorner);
    if (boundary_.obstacle) features(neighbors_.obstacle, &*boundary_.obstacle, touchObstacle);
}

double World::contactEnergy() const {
    const double kn = law_.kn, kt = law_.kt;
    double e = 0.0;
    const PairContacts& pc = neighbors_.pairs;
    // A wall spring is stored only while its contact is closed (or just
    // opened, before the next force evaluation drops it): all of them count.
    double wallSprings = 0.0;
    if (wallLaw_.friction)
        for (const FeatureContacts* c : {&neighbors_.segments, &neighbors_.corners, &neighbors_.obstacle})
            for (double xi : c->xi) wallSprings += 0.5 * kt * xi * xi;
    forEachClosedContact(
        [&](int k, double overlap) {
            e += 0.5 * kn * overlap * overlap;
            if (law_.friction) e += 0.5 * kt * pc.xi[k] * pc.xi[k];
        },
        [&](const FeatureContacts&, int, double overlap) { e += 0.5 * kn * overlap * overlap; });
    return e + wallSprings;
}

ContactCensus World::census() const {
    ContactCensus c;
    c.discs = particles_.size();
    c.candidatePairs = neighbors_.pairs.size();
    c.wallCandidates = neighbors_.segments.size() + neighbors_.corners.size() + neighbors_.obstacle.size();
    forEachClosedContact([&](int, double) { ++c.touchingPairs; },
                         [&](const FeatureContacts&, int, double) { ++c.touchingWalls; });
    return c;
}

}  // namespace hopperlab
