#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "studies/Optimize.h"
#include "sim/Random.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

// A noisy objective: Q(x) = top - curvature (x - peak)^2, the reference
// `none`, each sample with Gaussian noise of `sigma` from its own seed
// (point, sample), like the real evaluator. Records every request.
struct Synthetic {
    double peak = 2.2, top = 100.0, curvature = 20.0, none = 95.0, sigma = 2.0;
    bool decreasing = false;  // Q = top - 5 x instead: the best is at the low end
    std::uint64_t seed = 7;
    std::vector<EvaluationRequest> requests;
    int calls = 0;

    double mean(const SweepValue& v) const {
        if (!v) return none;
        return decreasing ? top - 5.0 * *v : top - curvature * (*v - peak) * (*v - peak);
    }
    double noise(int point, int sample) const {
        Random rng(sampleSeed(seed, std::uint64_t(point), std::uint64_t(sample)));
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
    Evaluator evaluator() {
        return [this](const std::vector<EvaluationRequest>& batch) {
            ++calls;
            std::vector<std::vector<double>> out;
            for (const EvaluationRequest& q : batch) {
                requests.push_back(q);
                std::vector<double> v;
                for (int s = q.firstSample; s < q.firstSample + q.count; ++s) v.push_back(mean(q.value) + noise(q.point, s));
                out.push_back(v);
            }
            return out;
        };
    }
};

OptimizeSettings settings(int budget, int perPoint = 4) {
    OptimizeSettings s;
    s.lo = 1.0;
    s.hi = 3.0;
    s.budget = budget;
    s.samplesPerPoint = perPoint;
    return s;
}

TEST(Optimize, NeverExceedsTheBudgetAndSeedsContinueEachPoint) {
    for (int perPoint : {2, 3, 4})
        for (int budget : {minimumBudget(perPoint), minimumBudget(perPoint) + 1, 33, 48, 64, 97, 200}) {
            if (budget < minimumBudget(perPoint)) continue;
            Synthetic f;
            const OptimizeResult r = optimize(settings(budget, perPoint), f.evaluator());
            int simulated = 0;
            for (const EvaluatedPoint& p : r.points) simulated += int(p.flowrates.size());
            EXPECT_LE(r.samplesUsed, budget) << budget << " " << perPoint;
            EXPECT_GE(r.samplesUsed, budget - 1) << "budget left unused: " << budget << " " << perPoint;
            EXPECT_EQ(simulated, r.samplesUsed);
            // Every (point, sample) once, each point's samples 0, 1, 2, ... in order.
            std::map<int, int> next;
            for (const EvaluationRequest& q : f.requests) {
                EXPECT_EQ(q.firstSample, next[q.point]) << "point " << q.point;
                next[q.point] += q.count;
            }
            ASSERT_GE(r.reference, 0);
            ASSERT_GE(r.best, 0);
            EXPECT_EQ(r.points[r.reference].point, 0);
            EXPECT_FALSE(r.points[r.reference].value.has_value());
            EXPECT_TRUE(r.points[r.best].value.has_value());
            // The reference has as many samples as the best's fresh confirmation.
            EXPECT_EQ(r.referenceFlowrate.count, r.bestFlowrate.count) << budget;
            EXPECT_EQ(int(r.points[r.best].flowrates.size()) - r.confirmFrom, r.bestFlowrate.count);
            EXPECT_GE(r.bestFlowrate.count, perPoint) << budget;
            for (const EvaluatedPoint& p : r.points)
                if (p.value) {
                    EXPECT_TRUE(*p.value >= 1.0 && *p.value <= 3.0) << *p.value;
                }
        }
}

TEST(Optimize, IsDeterministic) {
    Synthetic a, b;
    const OptimizeResult r1 = optimize(settings(64), a.evaluator());
    const OptimizeResult r2 = optimize(settings(64), b.evaluator());
    ASSERT_EQ(r1.points.size(), r2.points.size());
    for (std::size_t k = 0; k < r1.points.size(); ++k) {
        EXPECT_EQ(r1.points[k].value, r2.points[k].value);
        EXPECT_EQ(r1.points[k].flowrates, r2.points[k].flowrates);
        EXPECT_EQ(r1.points[k].stage, r2.points[k].stage);
    }
    EXPECT_EQ(r1.peak.location, r2.peak.location);
    EXPECT_EQ(r1.peak.locationError, r2.peak.locationError);
    EXPECT_EQ(r1.verdict.difference, r2.verdict.difference);
}

TEST(Optimize, FindsThePeakOfANoisyParabolaAndBeatsALowerReference) {
    double squares = 0.0;
    int runs = 0;
    for (double peak : {1.37, 2.2, 2.71})
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            Synthetic f;
            f.peak = peak;
            f.seed = seed;
            std::vector<std::string> stages;
            const OptimizeResult r = optimize(settings(96), f.evaluator(), [&](const OptimizeResult&, const std::string& s) {
                stages.push_back(s);
            });
            EXPECT_EQ(stages.front(), "grid");
            EXPECT_EQ(stages.back(), "confirm");
            EXPECT_GT(r.refinements, 0);
            ASSERT_TRUE(r.peak.ok);
            EXPECT_TRUE(r.peak.interior);
            EXPECT_TRUE(r.interior);
            // Noise of 2/s against a drop of 0.8/s at 0.2 from the peak.
            EXPECT_NEAR(r.peak.location, peak, 0.25) << peak << " seed " << seed;
            EXPECT_NEAR(*r.points[r.best].value, peak, 0.25) << peak << " seed " << seed;
            EXPECT_GT(r.peak.locationError, 0.0);
            EXPECT_LT(r.peak.locationError, 0.3);
            squares += (r.peak.location - peak) * (r.peak.location - peak);
            ++runs;
            // Q_best ~ 100 +- 0.5, Q_none ~ 95 +- 0.5: about 7 combined errors.
            EXPECT_NEAR(r.bestFlowrate.mean, 100.0, 2.0);
            EXPECT_NEAR(r.referenceFlowrate.mean, 95.0, 2.0);
            EXPECT_TRUE(r.verdict.beats);
            EXPECT_GT(r.verdict.sigmas, 3.0);
            EXPECT_NEAR(r.verdict.combinedError, std::hypot(r.bestFlowrate.stderror, r.referenceFlowrate.stderror),
                        1e-12);
        }
    EXPECT_LT(std::sqrt(squares / runs), 0.12);
}

// The verdict uses fresh samples at the chosen point: with no obstacle
// exactly as good as the peak, "beats" comes out about as often as a
// one-sided 2-sigma excursion (2.3% for normal means, 4.6% for t with 6
// degrees of freedom), not the much higher rate the samples that chose the
// point (the best of several noisy means) would give. At a true rate of 5%
// the chance of 12 or more in 100 is 0.5%; a 1-sigma verdict (16%) would
// give 12 or more with probability 89%.
TEST(Optimize, DoesNotBeatAReferenceAsHighMoreOftenThanChance) {
    int beats = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
        Synthetic f;
        f.none = 100.0;
        f.seed = seed;
        const OptimizeResult r = optimize(settings(64), f.evaluator());
        beats += r.verdict.beats;
        if (seed == 1) {
            EXPECT_FALSE(r.verdict.beats) << r.verdict.difference << " +- " << r.verdict.combinedError;
        }
    }
    EXPECT_LT(beats, 12);
}

TEST(Optimize, BestAtTheEndOfTheRangeIsNotInterior) {
    Synthetic f;
    f.decreasing = true;
    const OptimizeResult r = optimize(settings(48), f.evaluator());
    EXPECT_FALSE(r.peak.interior);
    EXPECT_FALSE(r.interior);
    EXPECT_DOUBLE_EQ(*r.points[r.best].value, 1.0);
    // A vertex just past the end with the best mean inside (noise seed 3
    // does that): the optimum is at the end of the range, not interior.
    Synthetic g;
    g.peak = 0.95;
    g.seed = 3;
    const OptimizeResult q = optimize(settings(64), g.evaluator());
    EXPECT_TRUE(q.peak.interior);
    EXPECT_FALSE(q.interior) << q.peak.location;
    EXPECT_LT(q.peak.location, 1.025);
}

TEST(Optimize, VerdictNeedsMoreThanTwoCombinedErrors) {
    const Verdict yes = compareWithNoObstacle({10.0, 1.0, 4}, {7.0, 1.0, 4});
    EXPECT_DOUBLE_EQ(yes.difference, 3.0);
    EXPECT_DOUBLE_EQ(yes.combinedError, std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(yes.sigmas, 3.0 / std::sqrt(2.0));
    EXPECT_TRUE(yes.beats);                                                     // 3 > 2 x 1.41
    EXPECT_EQ(kVerdictSigmas, 2.0);
    const Verdict between = compareWithNoObstacle({10.0, 1.0, 4}, {8.0, 1.0, 4});
    EXPECT_DOUBLE_EQ(between.sigmas, 2.0 / std::sqrt(2.0));
    EXPECT_FALSE(between.beats);                                                // 2 < 2.83
    EXPECT_TRUE(compareWithNoObstacle({10.0, 1.0, 4}, {8.0, 1.0, 4}, 1.0).beats);  // a 1-sigma threshold
    EXPECT_FALSE(compareWithNoObstacle({10.0, 1.0, 4}, {9.0, 1.0, 4}).beats);   // 1 < 2.83
    EXPECT_FALSE(compareWithNoObstacle({8.0, 1.0, 4}, {10.0, 1.0, 4}).beats);   // lower
    EXPECT_FALSE(compareWithNoObstacle({NAN, NAN, 0}, {10.0, 1.0, 4}).beats);
}

TEST(Optimize, PlanRefusesWhatCannotWork) {
    EXPECT_THROW(planOptimize(settings(minimumBudget(4) - 1, 4)), std::invalid_argument);
    EXPECT_THROW(planOptimize(settings(64, 1)), std::invalid_argument);
    OptimizeSettings s = settings(64);
    s.lo = 3.0;
    s.hi = 3.0;
    EXPECT_THROW(planOptimize(s), std::invalid_argument);
    const OptimizePlan p = planOptimize(settings(64));
    EXPECT_EQ(p.gridPoints, 5);
    EXPECT_GE(p.reserve, 8);
    EXPECT_LE(p.gridPoints * 4 + p.reserve, 64);
}

// ---- the command, end to end, on a tiny scene ----

struct Outcome {
    int exitCode;
    std::string output;
};

Outcome hopperlab(const std::string& args) {
    const std::string command = std::string(HOPPERLAB_EXE) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::vector<double> readDoubles(const fs::path& file, const char* dataset) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return {};
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    std::vector<double> v;
    if (d >= 0) {
        const hid_t space = H5Dget_space(d);
        v.resize(std::size_t(H5Sget_simple_extent_npoints(space)));
        H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(d);
    }
    H5Fclose(f);
    return v;
}

class OptimizeCommand : public ::testing::Test {
protected:
    void SetUp() override {
        tiny = (dir / "tiny.yaml").string();
        std::ofstream(tiny) << testing::kTinyExperimentYaml;
    }
    testing::ScratchFolder dir{"optimize"};
    std::string tiny;
};

TEST_F(OptimizeCommand, WritesResultsReportAndVerdictAndRepeatsEveryNumber) {
    const std::string common = tiny + " --budget 10 --samples-per-point 2 --duration 2";
    const Outcome a = hopperlab("optimize " + common + " --jobs 2 --out " + (dir / "a").string());
    ASSERT_EQ(a.exitCode, 0) << a.output;
    for (const char* s : {"verdict: the best obstacle (D = ", "no obstacle:", "samples used:   10 of a budget of 10",
                          "grid", "reference", "results: "})
        EXPECT_NE(a.output.find(s), std::string::npos) << s << "\n" << a.output;
    EXPECT_TRUE(fs::exists(dir / "a" / "optimize.h5"));
    ASSERT_TRUE(fs::exists(dir / "a" / "optimize.md"));
    std::ifstream md(dir / "a" / "optimize.md");
    const std::string text((std::istreambuf_iterator<char>(md)), {});
    EXPECT_NE(text.find("**Verdict:** the best obstacle"), std::string::npos) << text;
    if (a.output.find("note: no plot") == std::string::npos) {
        EXPECT_TRUE(fs::exists(dir / "a" / "flowrate_vs_obstacle_diameter.png")) << a.output;
    }
    const std::vector<double> samples = readDoubles(dir / "a" / "optimize.h5", "/flowrate/samples");
    const std::vector<double> count = readDoubles(dir / "a" / "optimize.h5", "/flowrate/count");
    double total = 0;
    for (double c : count) total += c;
    EXPECT_EQ(total, 10.0);
    {
        // Provenance: the build, and each sample's seed (0 past the point's count).
        const hid_t f = H5Fopen((dir / "a" / "optimize.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        for (const char* name : {"hopperlab_version", "git_commit", "compiler", "build_flags", "created", "host",
                                 "command_line"})
            EXPECT_GT(H5Aexists(f, name), 0) << name;
        const hid_t d = H5Dopen2(f, "/samples/seed", H5P_DEFAULT);
        ASSERT_GE(d, 0);
        std::vector<std::uint64_t> seeds(samples.size());
        H5Dread(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, seeds.data());
        H5Dclose(d);
        H5Fclose(f);
        const std::vector<double> seedIndex = readDoubles(dir / "a" / "optimize.h5", "/points/seed_index");
        const std::size_t S = samples.size() / count.size();
        for (std::size_t k = 0; k < count.size(); ++k)
            for (std::size_t s = 0; s < S; ++s)
                EXPECT_EQ(seeds[k * S + s], s < count[k] ? sampleSeed(5, std::uint64_t(seedIndex[k]), s) : 0u)
                    << k << ", " << s;
    }
    // The same command on one thread: the same points and samples, bit for bit.
    const Outcome b = hopperlab("optimize " + common + " --jobs 1 --out " + (dir / "b").string());
    ASSERT_EQ(b.exitCode, 0) << b.output;
    const std::vector<double> again = readDoubles(dir / "b" / "optimize.h5", "/flowrate/samples");
    ASSERT_EQ(samples.size(), again.size());
    ASSERT_FALSE(samples.empty());
    for (std::size_t k = 0; k < samples.size(); ++k)
        if (!std::isnan(samples[k]) || !std::isnan(again[k])) {
            EXPECT_EQ(samples[k], again[k]) << k;
        }
    const std::vector<double> va = readDoubles(dir / "a" / "optimize.h5", "/points/value"),
                              vb = readDoubles(dir / "b" / "optimize.h5", "/points/value");
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t k = 0; k < va.size(); ++k) EXPECT_TRUE(va[k] == vb[k] || (std::isnan(va[k]) && std::isnan(vb[k])));
    auto verdict = [](const std::string& out) {
        const auto at = out.find("verdict:");
        return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
    };
    EXPECT_FALSE(verdict(a.output).empty());
    EXPECT_EQ(verdict(a.output), verdict(b.output));
}

// optimize.h5 is written beside itself and renamed, as results.h5 is: a
// write that fails says so, names the file, removes what it wrote and
// leaves the earlier optimize.h5 byte for byte.
TEST_F(OptimizeCommand, AFailedWriteLeavesTheEarlierFileAsItWas) {
    const std::string args = "optimize " + tiny + " --budget 10 --samples-per-point 2 --duration 2 --quiet --out " +
                             (dir / "a").string();
    ASSERT_EQ(hopperlab(args).exitCode, 0);
    auto bytes = [](const fs::path& f) {
        std::ifstream in(f, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    const fs::path h5 = dir / "a" / "optimize.h5";
    const std::string before = bytes(h5);
    ASSERT_FALSE(before.empty());
    // A directory with something in it where the partial file must go: HDF5
    // cannot create the file, and nothing can remove the directory.
    const fs::path blocker = dir / "a" / "optimize.h5.partial";
    fs::create_directories(blocker / "inside");
    const Outcome o = hopperlab(args);
    EXPECT_EQ(o.exitCode, 1) << o.output;
    EXPECT_NE(o.output.find("cannot write " + h5.string()), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("is left as it was"), std::string::npos) << o.output;
    EXPECT_EQ(bytes(h5), before);
}

TEST_F(OptimizeCommand, BadFlagsAndSweepsExitWithTwo) {
    const std::string out = " --out " + (dir / "bad").string();
    const Outcome help = hopperlab("optimize --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.output.find("--samples-per-point"), std::string::npos) << help.output;
    struct Case {
        std::string args, message;
    };
    const std::string angleSweep = (dir / "angles.yaml").string();
    std::ofstream(angleSweep) << "name: angles\nscene:\n  particles: {count: 120}\n"
                                 "sweep:\n  - {parameter: hopper.angle, values: [30, 35]}\n";
    for (const Case& c : std::vector<Case>{
             {tiny + " --over width", "--over"},
             {tiny + " --range 3:1", "--range: expected LO:HI"},
             {tiny + " --range 1:x", "--range: expected LO:HI"},
             {tiny + " --range 20:30", "fits this hopper"},
             {tiny + " --budget 9 --samples-per-point 2", "too small"},
             {tiny + " --samples-per-point 1", "--samples-per-point"},
             {tiny + " --angle 95", "--angle"},
             {tiny + " --duration 0.5", "--duration"},
             {angleSweep, "sweep[0] (hopper.angle): optimize searches one scene"},
             {(dir / "missing.yaml").string(), "missing.yaml"},
             {tiny + " --budget 30 --samples-per-point 2 --max-hours 0.00001", "not started. Pass --yes"},
         }) {
        const Outcome o = hopperlab("optimize " + c.args + out);
        EXPECT_EQ(o.exitCode, 2) << c.args << "\n" << o.output;
        EXPECT_NE(o.output.find(c.message), std::string::npos) << c.args << "\n" << o.output;
    }
    EXPECT_FALSE(fs::exists(dir / "bad" / "optimize.h5"));
}

}  // namespace
}  // namespace hopperlab
