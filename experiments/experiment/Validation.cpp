#include "experiment/Validation.h"

#include <cmath>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "experiment/FigureSizes.h"
#include "sim/Hopper.h"
#include "sim/Placement.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace {

// Limits that keep hostile or mistaken input from costing more than a
// moment to reject: placementCapacity lays out every lattice site of the
// box, and a step count must fit a long long.
constexpr double kMaxLatticeSitesPerPoint = 2e6;
// About 10,000 distinct default hoppers (a few seconds); the fuzzer, which
// would spend most of its time there, gets a tenth.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr double kMaxLatticeSitesPerExperiment = 4e6;
#else
constexpr double kMaxLatticeSitesPerExperiment = 4e7;
#endif
constexpr double kMaxStepsPerSample = 1e12;

// An error at a field of the experiment's file.
[[noreturn]] void fail(const Experiment& e, SourceMark mark, const std::string& path, const std::string& message) {
    throw InputError(e.sourcePath, mark, path, message);
}

}  // namespace

ObstacleProblem obstacleProblem(const SceneDef& scene) {
    const HopperDef& h = scene.hopper;
    if (!h.obstacle) return {};
    if (h.obstacle->height + 0.5 * h.obstacle->diameter >= 0.5 * h.boxHeight) {
        std::ostringstream msg;
        msg << "the obstacle (D = " << h.obstacle->diameter << " m, H = " << h.obstacle->height << " m) reaches "
            << h.obstacle->height + 0.5 * h.obstacle->diameter
            << " m above the neck, past the top of the box (box.height / 2 = " << 0.5 * h.boxHeight << " m)";
        return {ObstacleProblem::Kind::PastTop, msg.str()};
    }
    const Hopper hopper(h);
    if (hopper.aperture() <= 0.0) {
        std::ostringstream msg;
        msg << "the obstacle (D = " << h.obstacle->diameter << " m, H = " << h.obstacle->height
            << " m) overlaps a hopper wall by " << -hopper.aperture() << " m";
        return {ObstacleProblem::Kind::OverlapsWall, msg.str()};
    }
    return {};
}

void validateOutputs(const Experiment& e) {
    auto at = [&](const std::string& path) {
        auto it = e.marks.find(path);
        return it != e.marks.end() ? it->second : SourceMark{};
    };
    auto checkIndices = [&](const std::vector<int>& v, int limit, const std::string& path, const char* what) {
        for (int i : v)
            if (i >= limit)
                fail(e, at(path), path,
                     std::string(what) + " " + std::to_string(i) + " does not exist; there are " +
                         std::to_string(limit));
    };
    auto checkTime = [&](double t, const std::string& path) {
        if (t > e.run.duration)
            fail(e, at(path), path,
                 "time " + std::to_string(t) + " s is past run.duration (" + std::to_string(e.run.duration) + " s)");
    };
    if (const auto& s = e.outputs.snapshots) {
        // Before resolving `every`, which would list every frame time.
        if ((s->every && e.run.duration / *s->every >= 100000) || s->times.size() > 100000)
            fail(e, at("outputs.snapshots.times"), "outputs.snapshots.times", "more than 100000 frames per sample");
        for (double t : s->resolvedTimes(e.run.duration)) checkTime(t, "outputs.snapshots.times");
        checkIndices(s->samples, e.run.samples, "outputs.snapshots.samples", "sample");
        checkIndices(s->points, e.pointCount(), "outputs.snapshots.points", "point");
        if (const std::string problem = snapshotSizeProblem(s->size, 1, s->speedMax); !problem.empty())
            fail(e, at("outputs.snapshots.size"), "outputs.snapshots.size", problem);
    }
    if (const auto& t = e.outputs.trajectory) {
        if (e.run.duration / t->every >= 100000)
            fail(e, at("outputs.trajectory.every"), "outputs.trajectory.every", "more than 100000 frames per sample");
        checkIndices(t->samples, e.run.samples, "outputs.trajectory.samples", "sample");
        checkIndices(t->points, e.pointCount(), "outputs.trajectory.points", "point");
    }
    for (std::size_t k = 0; k < e.outputs.panels.size(); ++k) {
        const PanelOutputs& p = e.outputs.panels[k];
        const std::string path = "outputs.panels[" + std::to_string(k) + "]";
        checkTime(p.time, path + ".time");
        checkIndices({p.sample}, e.run.samples, path + ".sample", "sample");
        checkIndices(p.points, e.pointCount(), path + ".points", "point");
        // A panel draws its points side by side: each needs its share of the width.
        const int scenes = p.points.empty() ? e.pointCount() : int(p.points.size());
        if (const std::string problem = snapshotSizeProblem(p.size, scenes, p.speedMax); !problem.empty())
            fail(e, at(path + ".size"), path + ".size", problem);
    }
    auto swept = [&](const std::string& parameter) { return e.axisOf(parameter) >= 0; };
    for (std::size_t k = 0; k < e.outputs.plots.size(); ++k) {
        const PlotOutputs& p = e.outputs.plots[k];
        const std::string path = "outputs.plots[" + std::to_string(k) + "]";
        if (const std::string problem = plotSizeProblem(p.size); !problem.empty())
            fail(e, at(path + ".size"), path + ".size", problem);
        const bool needsX = p.type == PlotType::FlowrateVsParameter || p.type == PlotType::BandVsParameter ||
                            p.type == PlotType::OptimumVsParameter;
        if (needsX && p.x.empty()) fail(e, at(path), path + ".x", "missing: the swept parameter to plot against");
        if (!p.x.empty() && !swept(p.x))
            fail(e, at(path), path + ".x", "'" + p.x + "' is not a sweep parameter of this experiment");
        if (!p.curves.empty() && (!swept(p.curves) || p.curves == p.x))
            fail(e, at(path), path + ".curves", "'" + p.curves + "' is not another sweep parameter of this experiment");
        const bool flowrate = p.type == PlotType::FlowrateVsParameter || p.type == PlotType::FlowrateVsAperture ||
                              p.type == PlotType::OptimumVsParameter;
        if (!p.references.empty() && !flowrate)
            fail(e, at(path + ".references"), path + ".references",
                 "reference flowrates are drawn on flowrate_vs_parameter, flowrate_vs_aperture and "
                 "optimum_vs_parameter plots only");
        if (p.type != PlotType::OptimumVsParameter) continue;
        // The best flowrate is taken over an obstacle dimension at each x, so
        // x must vary on its own axis and some other axis must scan D or H.
        if (e.sweep[e.axisOf(p.x)].isUnion())
            fail(e, at(path), path + ".x",
                 "'" + p.x + "' is swept by a union member; plot the optimum against a whole axis such as hopper.angle");
        bool optimised = false;
        for (const std::string& q : {std::string("obstacle.diameter"), std::string("obstacle.height")})
            optimised = optimised || (q != p.x && swept(q));
        if (!optimised)
            fail(e, at(path), path + ".type",
                 "optimum_vs_parameter needs an obstacle.diameter or obstacle.height axis (or union member) "
                 "besides x to take the best flowrate over");
    }
}

void validatePoints(const Experiment& e) {
    const auto& marks = e.marks;
    // Where a field that the sweep does not set is written; at a sweep
    // point, with the point's index (as outputs.*.points count them) and
    // values first: a field valid in the base scene can fail where another
    // axis moves (120 discs fit d = 0.3 m, not d = 1.5 m), and the message
    // must say at which value. Its mark: the field's line, else the sweep's.
    auto fieldAt = [&](const std::string& field, int point) -> std::pair<SourceMark, std::string> {
        auto it = marks.find(field);
        SourceMark mark = it != marks.end() ? it->second : SourceMark{};
        if (e.sweep.empty()) return {mark, field};
        if (it == marks.end()) mark = e.sweep.front().mark;
        return {mark, "sweep point " + std::to_string(point) + " (" + e.pointLabel(point) + "): " + field};
    };
    // Blame a swept field's axis, or the field itself, or its section.
    // A union member is blamed only at its own points.
    auto blame = [&](const std::vector<std::string>& fields, int point) -> std::pair<SourceMark, std::string> {
        const std::vector<SweepSetting> settings = e.pointSettings(point);
        for (std::size_t a = 0; a < e.sweep.size(); ++a)
            for (const std::string& f : fields) {
                if (settings[a].parameter != f) continue;
                const std::string axis = "sweep[" + std::to_string(a) + "]";
                const std::string where = " (" + e.pointLabel(point) + ")";
                if (settings[a].member < 0) return {e.sweep[a].mark, axis + where};
                return {e.sweep[a].members[settings[a].member].mark,
                        axis + ".union[" + std::to_string(settings[a].member) + "]" + where};
            }
        for (const std::string& f : fields)
            if (marks.count("scene." + f)) return fieldAt("scene." + f, point);
        return fieldAt("scene." + fields.front(), point);
    };
    // Points that differ only in what placement ignores (count, mass,
    // contact, ...) share one capacity; the lattice work is capped.
    auto geometryOf = [](const SceneDef& s) {
        const HopperDef& h = s.hopper;
        return std::vector<double>{h.boxWidth, h.boxHeight, h.neckWidth, h.angleDeg,
                                   h.obstacle ? h.obstacle->diameter : -1.0, h.obstacle ? h.obstacle->height : -1.0,
                                   s.particles.diameter, s.particles.polydispersity};
    };
    auto latticeSitesOf = [](const SceneDef& s) {
        const double spacing = 1.1 * s.particles.diameter * (1.0 + s.particles.polydispersity);
        return (s.hopper.boxWidth / spacing + 1.0) * (s.hopper.boxHeight / (0.866 * spacing) + 1.0);
    };
    // The lattice work of the whole sweep, known before any of it is done.
    std::map<std::vector<double>, int> capacities;
    double latticeSites = 0.0;
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        const double sites = latticeSitesOf(s);
        if (sites <= kMaxLatticeSitesPerPoint && capacities.emplace(geometryOf(s), -1).second) latticeSites += sites;
    }
    if (latticeSites > kMaxLatticeSitesPerExperiment) {
        std::ostringstream msg;
        msg << "checking where the discs of every point fit would lay out " << latticeSites
            << " lattice sites; at most " << kMaxLatticeSitesPerExperiment << ": sweep fewer or smaller boxes";
        fail(e, e.sweep.empty() ? SourceMark{} : e.sweep.front().mark, "sweep", msg.str());
    }
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        const HopperDef& h = s.hopper;
        if (h.neckWidth >= h.boxWidth) {
            auto [m, path] = blame({"hopper.neck_width", "box.width"}, k);
            fail(e, m, path, "the neck (" + std::to_string(h.neckWidth) + " m) must be narrower than the box");
        }
        const double widest = s.particles.diameter * (1.0 + s.particles.polydispersity);
        if (widest >= h.neckWidth) {
            auto [m, path] = blame({"particles.diameter", "hopper.neck_width"}, k);
            fail(e, m, path,
                 "a disc of diameter " + std::to_string(s.particles.diameter) + " m cannot pass a neck of " +
                     std::to_string(h.neckWidth) + " m");
        }
        const Hopper hopper(h);
        // Thick walls narrow every gap by their radius: the clear gap must
        // still pass the widest disc.
        if (h.wallThickness > 0.0 && hopper.clearAperture() < widest) {
            auto [m, path] = blame({"hopper.wall_thickness"}, k);
            std::ostringstream msg;
            msg << "walls of thickness r_w = " << h.wallThickness << " m leave a clear "
                << (h.obstacle ? "aperture" : "neck") << " of " << hopper.clearAperture()
                << " m, narrower than a disc (" << widest << " m)";
            fail(e, m, path, msg.str());
        }
        if (const ObstacleProblem obstacle = obstacleProblem(s); obstacle.kind != ObstacleProblem::Kind::None) {
            // Blame first what moves the obstacle that way: H towards the top, D towards a wall.
            auto [m, path] = obstacle.kind == ObstacleProblem::Kind::PastTop
                                 ? blame({"obstacle.height", "obstacle.diameter", "obstacle"}, k)
                                 : blame({"obstacle.diameter", "obstacle.height", "obstacle"}, k);
            fail(e, m, path, obstacle.message);
        }
        const double sites = latticeSitesOf(s);
        if (!(sites <= kMaxLatticeSitesPerPoint)) {
            auto [m, path] = blame({"box.width", "box.height", "particles.diameter"}, k);
            std::ostringstream msg;
            msg << "the box (" << h.boxWidth << " m x " << h.boxHeight << " m) holds about " << sites
                << " lattice sites for discs of " << s.particles.diameter << " m; at most "
                << kMaxLatticeSitesPerPoint << " are allowed";
            fail(e, m, path, msg.str());
        }
        int& capacity = capacities[geometryOf(s)];
        if (capacity < 0) capacity = placementCapacity(hopper, s.particles);
        if (s.particles.count > capacity) {
            auto [m, path] = blame({"particles.count"}, k);
            std::ostringstream msg;
            msg << s.particles.count << " discs of diameter " << s.particles.diameter
                << " m cannot be placed in this hopper; at most " << capacity << " can";
            fail(e, m, path, msg.str());
        }
        const double tc = sceneCollisionTime(s);
        if (!std::isfinite(tc)) {
            auto [m, path] = blame({"contact.gamma_n", "contact.kn"}, k);
            fail(e, m, path, "the normal contact is overdamped (gamma_n^2 / 4 >= kn / m_eff): discs never separate");
        }
        if (!e.dtAuto && e.run.dt > largestStableTimeStep(s)) {
            std::ostringstream msg;
            msg << "dt = " << e.run.dt << " s is above the stability limit t_c / 5 = "
                << largestStableTimeStep(s) << " s (t_c = " << tc << " s)";
            auto [m, path] = fieldAt("run.dt", k);
            fail(e, m, path, msg.str());
        }
        const double dt = resolveTimeStep(s, e.run);
        if (!(e.run.duration / dt <= kMaxStepsPerSample)) {
            std::ostringstream msg;
            msg << e.run.duration << " s at dt = " << dt << " s is " << e.run.duration / dt
                << " steps per sample; at most " << kMaxStepsPerSample << " are allowed";
            auto [m, path] = fieldAt("run.duration", k);
            fail(e, m, path, msg.str());
        }
    }
}

void applyOverrides(Experiment& e, const RunOverrides& o) {
    if (o.samples) {
        if (*o.samples < 1) throw InputError("command line", {}, "--samples", "expected a whole number >= 1");
        e.run.samples = *o.samples;
    }
    if (o.duration) {
        if (!(*o.duration > e.run.warmup) || !std::isfinite(*o.duration))
            throw InputError("command line", {}, "--duration",
                             "expected a time longer than run.warmup (" + std::to_string(e.run.warmup) + " s)");
        e.run.duration = *o.duration;
        validatePoints(e);  // the steps per sample
    }
    validateOutputs(e);
}

}  // namespace hopperlab
