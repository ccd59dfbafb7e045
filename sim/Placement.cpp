#include "Placement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "Random.h"

namespace hopperlab {

namespace {

constexpr double kLatticeGap = 0.10;  // spacing = (1 + gap) * largest diameter

struct Sites {
    std::vector<Vec2> above;  // y >= y0, in lattice order
    std::vector<Vec2> below;  // y < y0, sorted from y = 0 upward
    double jitter = 0.0;      // a disc may move this far from its site
};

Sites latticeSites(const Hopper& hopper, const ParticleDef& def) {
    const double dMax = def.diameter * (1.0 + def.polydispersity);
    const double spacing = (1.0 + kLatticeGap) * dMax;
    const double Lx = hopper.def().boxWidth, Ly = hopper.def().boxHeight;
    // An even number of rows that tiles the period exactly, so the lattice
    // stays hexagonal across y = 0.
    int rows = int(Ly / (spacing * std::sqrt(3.0) / 2.0));
    rows -= rows % 2;
    const double rowHeight = Ly / rows;
    Sites sites;
    sites.jitter = 0.5 * (spacing - dMax);
    const double clearance = 0.5 * dMax + sites.jitter + 1e-9;
    for (int row = 0; row < rows; ++row) {
        const double y = (row + 0.5) * rowHeight;
        const double offset = (row % 2) * 0.5 * spacing;
        for (double x = 0.5 * spacing + offset; x < Lx; x += spacing) {
            const Vec2 site{x, y};
            if (!hopper.inside(site, clearance)) continue;
            (y >= hopper.neckHeight() ? sites.above : sites.below).push_back(site);
        }
    }
    return sites;
}

}  // namespace

int placementCapacity(const Hopper& hopper, const ParticleDef& particles) {
    const Sites s = latticeSites(hopper, particles);
    return int(s.above.size() + s.below.size());
}

Particles placeParticles(const Hopper& hopper, const ParticleDef& def, std::uint64_t seed) {
    Sites sites = latticeSites(hopper, def);
    const int capacity = int(sites.above.size() + sites.below.size());
    if (def.count > capacity)
        throw std::invalid_argument(std::to_string(def.count) +
                                    " particles do not fit in this hopper; at most " +
                                    std::to_string(capacity) + " can be placed");
    Random rng(seed);
    // Fisher-Yates over the sites above the neck: the first `count` are used.
    for (int k = int(sites.above.size()) - 1; k > 0; --k)
        std::swap(sites.above[k], sites.above[rng.below(std::uint64_t(k) + 1)]);
    std::vector<Vec2> chosen(sites.above.begin(),
                             sites.above.begin() + std::min<int>(def.count, sites.above.size()));
    for (int k = 0; int(chosen.size()) < def.count; ++k) chosen.push_back(sites.below[k]);

    Particles p;
    const double r0 = 0.5 * def.diameter;
    for (const Vec2& site : chosen) {
        const double r = r0 * (1.0 + def.polydispersity * rng.uniform(-1.0, 1.0));
        // Uniform in the disc of radius `jitter` around the site.
        const double a = 2.0 * M_PI * rng.uniform(), s = sites.jitter * std::sqrt(rng.uniform());
        p.add(site.x + s * std::cos(a), site.y + s * std::sin(a), r, def.mass * (r / r0) * (r / r0));
    }
    return p;
}

}  // namespace hopperlab
