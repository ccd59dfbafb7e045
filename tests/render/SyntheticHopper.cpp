#include "SyntheticHopper.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hopperlab::render::testing {

namespace {

constexpr double kBoxWidth = 12.0, kBoxHeight = 32.0;
constexpr double kNeckY = 16.0, kHalfNeck = 1.0, kCentreX = 6.0;
constexpr double kRadius = 0.1585;
const double kTanTheta = std::tan(30.0 * M_PI / 180.0);
const double kCosTheta = std::cos(30.0 * M_PI / 180.0);

// A fixed linear congruential generator (Park-Miller) with its own mapping
// to [0, 1): std's distributions differ between library versions, and the
// goldens must not.
class Lcg {
public:
    explicit Lcg(std::uint32_t seed) : state_(seed) {}
    double uniform() {
        state_ = static_cast<std::uint32_t>((static_cast<std::uint64_t>(state_) * 48271u) % 2147483647u);
        return (state_ - 1) / 2147483646.0;
    }
    double normal() {
        const double u1 = std::max(uniform(), 1e-12), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }

private:
    std::uint32_t state_;
};

// Inside the hourglass with a disc's clearance from every wall and the obstacle.
bool fits(double x, double y, double obstacleRadius, double obstacleY) {
    if (x < kRadius || x > kBoxWidth - kRadius) return false;
    // Perpendicular clearance r from a wall inclined at theta to the vertical
    // is a horizontal clearance r / cos(theta).
    if (std::abs(x - kCentreX) > kHalfNeck + std::abs(y - kNeckY) * kTanTheta - kRadius / kCosTheta) return false;
    if (obstacleRadius > 0.0 && std::hypot(x - kCentreX, y - obstacleY) < obstacleRadius + kRadius) return false;
    return true;
}

void addParticle(SnapshotFrame& frame, double x, double y, double speed) {
    frame.x.push_back(x);
    frame.y.push_back(y);
    frame.radius.push_back(kRadius);
    frame.speed.push_back(speed);
}

}  // namespace

SnapshotFrame syntheticHopperFrame(const SyntheticScene& scene) {
    SnapshotFrame frame;
    frame.boxWidth = kBoxWidth;
    frame.boxHeight = kBoxHeight;
    frame.time = scene.time;
    frame.caption = scene.caption;
    const double wallTop = kNeckY + (kCentreX - kHalfNeck) / kTanTheta;     // 24.66
    const double wallBottom = kNeckY - (kCentreX - kHalfNeck) / kTanTheta;  // 7.34
    for (double side : {-1.0, 1.0}) {
        const double outer = kCentreX + side * kCentreX, neck = kCentreX + side * kHalfNeck;
        frame.walls.push_back({outer, kBoxHeight, outer, wallTop});
        frame.walls.push_back({outer, wallTop, neck, kNeckY});
        frame.walls.push_back({neck, kNeckY, outer, wallBottom});
        frame.walls.push_back({outer, wallBottom, outer, 0.0});
    }
    const double obstacleRadius = 0.5 * scene.obstacleDiameter;
    const double obstacleY = kNeckY + scene.obstacleHeight;
    if (obstacleRadius > 0.0) frame.obstacles.push_back({kCentreX, obstacleY, obstacleRadius});
    // The default band: |y - y0| <= 0.05 m across the neck.
    frame.band = Region{kCentreX - kHalfNeck, kNeckY - 0.05, kCentreX + kHalfNeck, kNeckY + 0.05};

    Lcg random(12345);
    // A small sample leaves the periodic edge free: put a disc across it at
    // each end, drawn clipped at y = 0 and y = Ly. (A large one straddles it
    // with its bottom row below.)
    const bool dense = scene.particles > 1500;
    if (!dense) {
        addParticle(frame, 2.5, 0.05, 3.9);
        addParticle(frame, 9.4, kBoxHeight - 0.06, 0.3);
    }
    // The jet below the neck: rows of three, speeding up as they fall.
    for (double y = kNeckY - 0.35; y > 9.0 && static_cast<int>(frame.x.size()) + 3 <= scene.particles; y -= 0.4) {
        for (double dx : {-0.4, 0.0, 0.4}) {
            addParticle(frame, kCentreX + dx + 0.04 * (random.uniform() - 0.5), y,
                        2.0 + 0.35 * (kNeckY - y) + 0.2 * random.uniform());
        }
    }
    // The heap: hexagonal rows from the neck up; rows that would leave the
    // top continue from the bottom edge, as a large sample does. A row that
    // cannot be completed is filled from the middle out, like a heap's crown.
    const double diameter = 2.0 * kRadius, rowPitch = diameter * std::sqrt(3.0) / 2.0;
    int row = 0;
    bool upper = true;
    double y = kNeckY + kRadius;
    while (static_cast<int>(frame.x.size()) < scene.particles) {
        if (upper && y > kBoxHeight - diameter) {
            upper = false;
            y = 0.0;
            row = 0;
        } else if (!upper && y > kNeckY - 6.0) {
            break;  // the box is full; never happens at the counts used here
        }
        std::vector<double> sites;
        for (double x = kRadius + (row % 2) * kRadius; x <= kBoxWidth - kRadius; x += diameter) {
            if (upper ? fits(x, y, obstacleRadius, obstacleY) : fits(x, y, 0.0, 0.0)) sites.push_back(x);
        }
        const size_t room = static_cast<size_t>(scene.particles) - frame.x.size();
        if (sites.size() > room) {
            std::stable_sort(sites.begin(), sites.end(),
                             [](double a, double b) { return std::abs(a - kCentreX) < std::abs(b - kCentreX); });
            sites.resize(room);
        }
        for (double x : sites) {
            // Slow in the bulk, faster in the funnel above the neck and
            // fastest at the neck: the shape of a draining heap.
            const double height = upper ? y : y + kBoxHeight;
            const double toNeck = std::hypot(x - kCentreX, height - kNeckY);
            const double funnel = std::exp(-std::abs(x - kCentreX) / 0.9 - (height - kNeckY) / 5.0);
            const double speed = 0.1 + 2.0 * std::exp(-toNeck / 1.4) + 0.8 * funnel + 0.05 * random.uniform();
            addParticle(frame, x, y, speed);
        }
        y += rowPitch;
        ++row;
    }
    return frame;
}

PlotSpec flowrateVersusDiameterPlot() {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.title = "Flowrate against obstacle diameter (H = 3 m)";
    spec.xLabel = "obstacle diameter D (m)";
    spec.yLabel = "flowrate Q (s⁻¹)";
    struct Angle {
        double theta, q0, peak;
    };
    for (const Angle& angle : {Angle{30.0, 21.4, 2.9}, Angle{45.0, 17.8, 2.1}}) {
        Series series;
        series.kind = SeriesKind::MarkersWithLine;
        series.label = "θ = " + std::to_string(static_cast<int>(angle.theta)) + "°";
        series.colorIndex = angle.theta == 30.0 ? 0 : 1;
        for (int i = 0; i <= 10; ++i) {
            const double d = 1.0 + 0.2 * i;
            // A waiting-room bump near D = 1.8 m, then clogging as the
            // apertures close.
            const double q = angle.q0 + angle.peak * std::exp(-std::pow((d - 1.8) / 0.45, 2.0)) -
                             4.0 * std::pow(std::max(0.0, d - 2.3), 2.0);
            series.x.push_back(d);
            series.y.push_back(q);
            series.yerr.push_back(0.25 + 0.08 * i);
        }
        spec.series.push_back(series);
        spec.referenceLines.push_back({angle.q0, "no obstacle, " + series.label, series.colorIndex});
    }
    return spec;
}

PlotSpec velocityDensityScatterPlot() {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.title = "Velocity against density at the neck";
    spec.xLabel = "band density ρ (m⁻²)";
    spec.yLabel = "mean downward speed V (m/s)";
    const double critical = 6.0, free = 3.1, slope = -0.55;
    const auto fit = [&](double rho) { return rho < critical ? free + 0.04 * (rho - critical) : free + slope * (rho - critical); };
    Lcg random(777);
    Series dots;
    dots.kind = SeriesKind::Dots;
    dots.label = "band snapshots";
    dots.colorIndex = 5;
    for (int i = 0; i < 800; ++i) {
        const double rho = 2.5 + 7.0 * random.uniform();
        dots.x.push_back(rho);
        dots.y.push_back(fit(rho) + 0.35 * random.normal());
    }
    Series averages;
    averages.kind = SeriesKind::Markers;
    averages.fill = MarkerFill::Open;
    averages.label = "time averages";
    averages.colorIndex = 0;
    averages.markerIndex = 0;
    for (double rho : {3.4, 4.3, 5.1, 5.8, 6.6, 7.5, 8.4}) {
        averages.x.push_back(rho);
        averages.y.push_back(fit(rho) + 0.05 * random.normal());
    }
    Series line;
    line.kind = SeriesKind::Line;
    line.label = "bilinear fit";
    line.colorIndex = 1;
    line.x = {2.5, critical, 9.5};
    line.y = {fit(2.5), fit(critical), fit(9.5)};
    spec.series = {dots, averages, line};
    spec.verticalMarkers.push_back({critical, "critical density ρ* = 6.0 m⁻²", 6});
    return spec;
}

PlotSpec errorVersusCostLogLogPlot() {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.xLog = true;
    spec.yLog = true;
    spec.title = "Flowrate error against cost (D = 2 m, H = 3 m)";
    spec.xLabel = "wall time per sample (s)";
    spec.yLabel = "|Q − Q_{ref}| (s⁻¹)";
    const double floor = 2.8e-4;  // standard error of the reference run
    struct Integrator {
        const char* name;
        std::vector<double> cost;
        double error0, cost0, order;
        std::vector<double> scatter;  // fixed "noise", so the golden is fixed
    };
    const Integrator integrators[] = {
        {"velocity Verlet", {0.5, 1, 2, 5, 10, 20, 50, 100}, 0.25, 0.5, 1.0,
         {1.00, 1.07, 0.94, 1.05, 0.96, 1.08, 0.93, 1.04}},
        {"Gear 5th order", {1, 2, 5, 10, 20, 50, 100, 200}, 0.3, 1.0, 1.6,
         {1.00, 0.95, 1.06, 0.97, 1.09, 0.92, 1.05, 0.72}},
    };
    int index = 0;
    for (const Integrator& integrator : integrators) {
        Series series;
        series.kind = SeriesKind::MarkersWithLine;
        series.label = integrator.name;
        series.colorIndex = index;
        series.markerIndex = index;
        for (size_t i = 0; i < integrator.cost.size(); ++i) {
            const double truncation = integrator.error0 * std::pow(integrator.cost[i] / integrator.cost0, -integrator.order);
            const double error = std::hypot(truncation, floor) * integrator.scatter[i];
            series.x.push_back(integrator.cost[i]);
            series.y.push_back(error);
            series.yerr.push_back(0.1 * error + 0.75 * floor);  // the last Gear bar reaches below zero
        }
        spec.series.push_back(series);
        ++index;
    }
    spec.referenceLines.push_back({floor, "standard error of the reference", -1});
    spec.verticalMarkers.push_back({20.0, "cost of the production runs", 6});
    return spec;
}

PlotSpec survivalSemiLogPlot() {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.yLog = true;
    spec.title = "Runs still flowing (H = 3 m, 10⁴ runs each)";
    spec.xLabel = "time t (s)";
    spec.yLabel = "fraction still flowing P(t)";
    const double runs = 1e4;
    struct Aperture {
        const char* label;
        double tau;
    };
    Lcg random(2021);
    int index = 0;
    for (const Aperture& aperture : {Aperture{"aperture 3.0 d", 45.0}, Aperture{"aperture 3.5 d", 130.0}}) {
        Series counts;
        counts.kind = SeriesKind::Markers;
        counts.label = aperture.label;
        counts.colorIndex = index;
        counts.markerIndex = index;
        for (double t = 0.0; t <= 900.0; t += 50.0) {
            const double expected = runs * std::exp(-t / aperture.tau);
            const double k = std::max(0.0, std::round(expected + std::sqrt(expected) * random.normal()));
            counts.x.push_back(t);
            counts.y.push_back(k / runs);  // 0 once every run has clogged: skipped on the log axis
            counts.yerr.push_back(std::max(1.0, std::sqrt(k)) / runs);
        }
        Series fit;
        fit.kind = SeriesKind::Line;
        fit.lineStyle = LineStyle::Dashed;
        fit.label = "exp(−t/τ), τ = " + std::to_string(static_cast<int>(aperture.tau)) + " s";
        fit.colorIndex = index;
        const double tEnd = std::min(900.0, aperture.tau * std::log(runs));  // down to one run
        fit.x = {0.0, tEnd};
        fit.y = {1.0, std::exp(-tEnd / aperture.tau)};
        spec.series.push_back(counts);
        spec.series.push_back(fit);
        ++index;
    }
    spec.referenceLines.push_back({1.0 / runs, "one run of 10⁴", -1});
    return spec;
}

}  // namespace hopperlab::render::testing
