#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ScratchFolder.h"
#include "experiment/ExperimentLoader.h"
#include "figures/OptimizeFigures.h"
#include "results/Fits.h"
#include "results/OptimizeFile.h"
#include "results/OptimizeStudy.h"
#include "studies/Optimize.h"

// The optimize study's verdict and its optimum by hand (issue 40, point 1):
// a search whose every sample is known, the best point's samples that chose
// it differing from its fresh confirmation samples, and every number the
// summary, optimize.md and optimize.h5 print worked out here; and the
// parabola's vertex and its bootstrap error on data whose bootstrap
// distribution is known exactly.
namespace hopperlab {
namespace {

// The search with 2 samples per point and a budget of 10 (the least,
// 5 x 2), over D in [1, 3] (resolution (3 - 1) / 40 = 0.05). planOptimize:
// reserve max(2 x 2, ceil(0.3 x 10)) = 4, grid clamp((10 - 4) / 4, 3, 9) =
// 3 points, D = 1, 2, 3, 2 samples each (6 used). A zoom round would take 2
// x 2 more, leaving 0 < the reserve 4, so none; a sharpening round (3
// points) neither. The parabola through the three means (90, 102, 90) has
// its vertex at D = 2 exactly (symmetric neighbours), on the resolution
// grid and on the grid point D = 2, which is confirmed with half of the 4
// samples left (samples 2 and 3 of it), and no obstacle gets the other 2.
//
// Samples (1/s):  D = 1: 90, 90    D = 3: 90, 90
//                 D = 2: 100, 104 (the grid: they chose it), then 96, 98 (fresh)
//                 no obstacle: 94, 96
double sampleOf(const SweepValue& v, int s) {
    if (!v) return s == 0 ? 94.0 : 96.0;
    if (*v == 2.0) {
        const double d2[] = {100.0, 104.0, 96.0, 98.0};
        return d2[s];
    }
    if (*v == 1.0 || *v == 3.0) return 90.0;
    return 0.0;  // no other point is asked for; a 0 would show in every number
}

Evaluator knownSamples() {
    return [](const std::vector<EvaluationRequest>& batch) {
        std::vector<std::vector<double>> out;
        for (const EvaluationRequest& q : batch) {
            std::vector<double>& v = out.emplace_back();
            for (int s = q.firstSample; s < q.firstSample + q.count; ++s) v.push_back(sampleOf(q.value, s));
        }
        return out;
    };
}

OptimizeStudy study() {
    OptimizeStudy st;
    st.experiment = parseExperiment(R"(
name: known
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5}
)",
                                    "known.yaml");
    st.parameter = findSceneParameter("obstacle.diameter");
    st.over = "diameter";
    st.settings.lo = 1.0;
    st.settings.hi = 3.0;
    st.settings.budget = 10;
    st.settings.samplesPerPoint = 2;
    st.commandLine = "hopperlab optimize known.yaml --budget 10 --samples-per-point 2";
    return st;
}

// By hand, from the samples above:
//   best, fresh (96, 98):       mean 97, se sqrt(((96-97)^2 + (98-97)^2) / 1) / sqrt(2) = 1
//   no obstacle (94, 96):       mean 95, se 1
//   difference 97 - 95 = 2, combined error sqrt(1^2 + 1^2) = 1.41421, 2 / 1.41421 = 1.41 errors:
//   not more than two errors (2 < 2.83), so it does not beat no obstacle.
//   every sample at D = 2 (100, 104, 96, 98): mean 99.5, deviations 0.5,
//   4.5, -3.5, -1.5, se sqrt(35 / 3) / 2 = 1.70783.
// With the samples that chose the point the verdict would flip: all four
// give 99.5 - 95 = 4.5 +- sqrt(1.708^2 + 1) = 1.979, 2.27 errors (beats);
// the grid's two, 102 - 95 = 7 +- sqrt(2^2 + 1) = 2.236, 3.13 errors (beats).
TEST(OptimumVerdict, ComparesTheBestPointsFreshSamplesWithNoObstacle) {
    const OptimizeResult r = optimize(study().settings, knownSamples());
    EXPECT_EQ(r.samplesUsed, 10);
    ASSERT_EQ(r.points.size(), 4u);  // D = 1, 2, 3, then no obstacle
    ASSERT_EQ(r.best, 1);
    EXPECT_EQ(*r.points[1].value, 2.0);
    EXPECT_EQ(r.points[1].stage, "grid, confirm");
    EXPECT_EQ(r.confirmFrom, 2);
    EXPECT_NEAR(r.bestFlowrate.mean, 97.0, 1e-12);
    EXPECT_NEAR(r.bestFlowrate.stderror, 1.0, 1e-12);
    EXPECT_EQ(r.bestFlowrate.count, 2);
    EXPECT_NEAR(r.referenceFlowrate.mean, 95.0, 1e-12);
    EXPECT_NEAR(r.referenceFlowrate.stderror, 1.0, 1e-12);
    EXPECT_EQ(r.referenceFlowrate.count, 2);
    EXPECT_NEAR(r.verdict.difference, 2.0, 1e-12);
    EXPECT_NEAR(r.verdict.combinedError, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(r.verdict.sigmas, std::sqrt(2.0), 1e-12);
    EXPECT_FALSE(r.verdict.beats);
    // The vertex: neighbours 90 and 90 in every bootstrap resample (their
    // samples are equal), so the vertex is at D = 2 in each and its
    // bootstrap spread is 0; the parabola's top is the middle mean, 99.5.
    ASSERT_TRUE(r.peak.ok);
    EXPECT_TRUE(r.interior);
    EXPECT_NEAR(r.peak.location, 2.0, 1e-12);
    EXPECT_LT(r.peak.locationError, 1e-6);
    EXPECT_NEAR(r.peak.value, 99.5, 1e-9);
    // The top's bootstrap spread is that of the mean of 4 samples drawn
    // from (100, 104, 96, 98): sqrt((0.25 + 20.25 + 12.25 + 2.25) / 4 / 4) =
    // sqrt(35 / 16) = 1.479; 400 resamples estimate it within a few percent.
    EXPECT_NEAR(r.peak.valueError, std::sqrt(35.0 / 16.0), 0.1 * std::sqrt(35.0 / 16.0));
}

std::string fileText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

double numberAttributeOf(const std::filesystem::path& file, const char* name) {
    double v = NAN;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return v;
    if (H5Aexists(f, name) > 0) {
        const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
        const hid_t type = H5Aget_type(a);
        if (H5Tget_class(type) == H5T_INTEGER) {
            long long i = 0;
            H5Aread(a, H5T_NATIVE_LLONG, &i);
            v = double(i);
        } else {
            H5Aread(a, H5T_NATIVE_DOUBLE, &v);
        }
        H5Tclose(type);
        H5Aclose(a);
    }
    H5Fclose(f);
    return v;
}

std::string textAttributeOf(const std::filesystem::path& file, const char* name) {
    std::string value = "<missing>";
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return value;
    if (H5Aexists(f, name) > 0) {
        const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
        const hid_t type = H5Aget_type(a);
        char* text = nullptr;
        if (H5Aread(a, type, &text) >= 0 && text) value = text;
        H5free_memory(text);
        H5Tclose(type);
        H5Aclose(a);
    }
    H5Fclose(f);
    return value;
}

// The same search, as the reader sees it: the printed summary, optimize.md
// and optimize.h5 say 97 +- 1 over 2 fresh samples for the best, 95 +- 1
// for no obstacle, 2 +- 1.41 (1.4 errors) between them and "does not
// beat", with the four samples at D = 2 (99.5 +- 1.71) shown only as such.
TEST(OptimumVerdict, TheSummaryTheReportAndTheFileSayTheNumbersWorkedOutByHand) {
    const OptimizeStudy st = study();
    const OptimizeResult r = optimize(st.settings, knownSamples());
    const std::string verdictTail =
        " m) does not beat no obstacle by more than two combined standard errors: it differs by 2.00 +- 1.41 1/s "
        "(1.4 combined standard errors)";
    const std::string verdict = verdictLine(st, r);
    EXPECT_EQ(verdict.rfind("the best obstacle (D = 2 +- ", 0), 0u) << verdict;
    ASSERT_GE(verdict.size(), verdictTail.size());
    EXPECT_EQ(verdict.substr(verdict.size() - verdictTail.size()), verdictTail) << verdict;

    char* buffer = nullptr;
    std::size_t size = 0;
    std::FILE* out = open_memstream(&buffer, &size);
    ASSERT_NE(out, nullptr);
    printOptimizeSummary(out, st, r);
    std::fclose(out);
    const std::string summary(buffer, size);
    std::free(buffer);
    for (const char* line :
         {"best obstacle:  D = 2 m, Q = 97.00 +- 1.00 1/s over its 2 confirmation samples (fresh, not the ones that "
          "chose it; all 4 there: 99.50 +- 1.71)\n",
          "no obstacle:    Q = 95.00 +- 1.00 1/s over 2 samples\n",
          "difference:     2.00 +- 1.41 1/s (combined standard error sqrt(se1^2 + se2^2))\n",
          "fitted optimum: D = 2 +- ", "samples used:   10 of a budget of 10,"})
        EXPECT_NE(summary.find(line), std::string::npos) << line << "\n" << summary;
    EXPECT_NE(summary.find("verdict: " + verdict + "\n"), std::string::npos) << summary;

    testing::ScratchFolder dir("optimum-verdict");
    writeOptimizeReport((dir / "optimize.md").string(), st, r, false);
    const std::string md = fileText(dir / "optimize.md");
    for (const char* line : {"| best obstacle, D = 2 m, confirmation samples | 97.00 +- 1.00 | 2 |\n",
                             "| no obstacle | 95.00 +- 1.00 | 2 |\n",
                             "| difference (combined standard error) | 2.00 +- 1.41 (1.4 standard errors) | |\n",
                             ": D = 2.000 +- 0.000 m, Q = 99.50 +- ", " | 99.50 +- 1.71 | 4 |\n"})
        EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
    EXPECT_NE(md.find("**Verdict:** " + verdict + ".\n"), std::string::npos) << md;

    const std::filesystem::path h5 = dir / "optimize.h5";
    writeOptimizeFile(h5.string(), st, r);
    EXPECT_NEAR(numberAttributeOf(h5, "q_best"), 97.0, 1e-12);
    EXPECT_NEAR(numberAttributeOf(h5, "q_best_stderr"), 1.0, 1e-12);
    EXPECT_NEAR(numberAttributeOf(h5, "q_none"), 95.0, 1e-12);
    EXPECT_NEAR(numberAttributeOf(h5, "q_none_stderr"), 1.0, 1e-12);
    EXPECT_NEAR(numberAttributeOf(h5, "difference"), 2.0, 1e-12);
    EXPECT_NEAR(numberAttributeOf(h5, "combined_stderr"), std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(numberAttributeOf(h5, "sigmas"), std::sqrt(2.0), 1e-12);
    EXPECT_EQ(numberAttributeOf(h5, "beats_no_obstacle"), 0.0);
    EXPECT_EQ(numberAttributeOf(h5, "best_value"), 2.0);
    EXPECT_NEAR(numberAttributeOf(h5, "fitted_optimum"), 2.0, 1e-12);
    EXPECT_LT(numberAttributeOf(h5, "fitted_optimum_error"), 1e-6);
    EXPECT_NEAR(numberAttributeOf(h5, "fitted_peak_flowrate"), 99.5, 1e-9);
    EXPECT_EQ(numberAttributeOf(h5, "interior"), 1.0);
    EXPECT_EQ(numberAttributeOf(h5, "samples_used"), 10.0);
    EXPECT_EQ(textAttributeOf(h5, "verdict"), verdict);
}

// ---- the parabola's vertex and its bootstrap error ----

// Seven points on Q = 10 - 4 (D - 2.2)^2 but the last two, far off it: the
// best mean is at D = 2 (9.84 against 9.64 at 2.5), the parabola takes it
// and up to two neighbours on each side (D = 1 ... 3), which lie on the
// curve exactly, so the least-squares vertex is D = 2.2, Q = 10, whatever
// D = 3.5 and 4 hold. Every point's samples are equal, so every bootstrap
// resample is the data again: no spread.
TEST(PeakBootstrap, TheVertexIsThatOfTheBestMeanAndTwoNeighboursOnEachSide) {
    const std::vector<double> x = {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0};
    std::vector<std::vector<double>> q;
    for (double d : x) {
        const double v = d > 3.0 ? 0.0 : 10.0 - 4.0 * (d - 2.2) * (d - 2.2);
        q.push_back({v, v, v});
    }
    const PeakEstimate p = estimatePeak(x, q);
    ASSERT_TRUE(p.ok);
    EXPECT_TRUE(p.interior);
    EXPECT_NEAR(p.location, 2.2, 1e-9);
    EXPECT_NEAR(p.value, 10.0, 1e-9);
    EXPECT_LT(p.locationError, 1e-6);
    EXPECT_LT(p.valueError, 1e-6);
}

// Three points at D = 1, 2, 3; the left and middle ones' samples are
// equal (8, 8 and 10, 10), the right one's are 6 and 8. With means m-, m0,
// m+ at u = D - 2 = -1, 0, 1 the parabola is m0 + c1 u + c2 u^2 with c1 =
// (m+ - m-)/2, c2 = (m+ + m- - 2 m0)/2, its vertex u* = -c1 / (2 c2) and
// top m0 - c1^2 / (4 c2). The data (m+ = 7): c1 = -0.5, c2 = -2.5, u* =
// -0.1, D* = 1.9, top 10 + 0.05 - 0.025 = 10.025.
// A bootstrap resample draws the right point's two samples with
// replacement: m+ = 6 (probability 1/4), 7 (1/2) or 8 (1/4), so
//   m+ = 6: c1 = -1,   c2 = -3:   u* = -1/6,  top 10 + 1/12
//   m+ = 7:                       u* = -1/10, top 10 + 1/40
//   m+ = 8: c1 = 0:               u* = 0,     top 10
// E[u*] = -1/24 - 1/20 = -11/120, E[u*^2] = 1/144 + 1/200 = 43/3600,
// var = 43/3600 - 121/14400 = 51/14400: the location's bootstrap error is
// sqrt(51) / 120 = 0.059512. The top: E = 1/48 + 1/80 = 1/30 above 10,
// E[.^2] = 1/576 + 1/3200 = 59/28800, var = 59/28800 - 32/28800 = 3/3200:
// its error sqrt(3/3200) = 0.030619. Over 20000 resamples the estimated
// spread is within 0.4% (one standard deviation) of these; asserted at 2%.
TEST(PeakBootstrap, TheErrorsAreTheSpreadOfTheVertexOverResamplesWithinEachPoint) {
    const PeakEstimate p = estimatePeak({1.0, 2.0, 3.0}, {{8.0, 8.0}, {10.0, 10.0}, {6.0, 8.0}}, 20000, 3);
    ASSERT_TRUE(p.ok);
    EXPECT_TRUE(p.interior);
    EXPECT_NEAR(p.location, 1.9, 1e-12);
    EXPECT_NEAR(p.value, 10.025, 1e-12);
    const double locationError = std::sqrt(51.0) / 120.0, valueError = std::sqrt(3.0 / 3200.0);
    EXPECT_NEAR(p.locationError, locationError, 0.02 * locationError);
    EXPECT_NEAR(p.valueError, valueError, 0.02 * valueError);
}

}  // namespace
}  // namespace hopperlab
