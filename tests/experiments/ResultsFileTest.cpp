#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "results/ResultsFile.h"
#include "figures/RunReport.h"
#include "results/Statistics.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

std::vector<double> readDoubles(hid_t file, const char* path, std::vector<hsize_t>* shape = nullptr) {
    const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
    EXPECT_GE(set, 0) << path;
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    std::vector<double> v(n);
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(set);
    if (shape) *shape = dims;
    return v;
}

double readAttribute(hid_t file, const char* name) {
    double v = NAN;
    const hid_t a = H5Aopen(file, name, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    return v;
}

class ResultsFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        experiment = testing::tinyExperiment();
        result = runExperiment(experiment, {.jobs = 2, .progress = false});
    }
    testing::ScratchFolder dir{"results"};
    Experiment experiment;
    ExperimentResult result;
};

TEST_F(ResultsFileTest, HoldsTheDocumentedDatasetsWithTheRunsNumbers) {
    const std::string path = (dir / "results.h5").string();
    writeResults(path, experiment, result);
    EXPECT_FALSE(fs::exists(path + ".partial"));
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_EQ(readAttribute(f, "complete"), 1.0);
    EXPECT_DOUBLE_EQ(readAttribute(f, "dt"), result.points[0].dt);
    EXPECT_GT(H5Aexists(f, "experiment"), 0);

    std::vector<hsize_t> shape;
    const auto q = readDoubles(f, "/flowrate/samples", &shape);
    EXPECT_EQ(shape, (std::vector<hsize_t>{2, 3}));
    for (int k = 0; k < 2; ++k)
        for (int s = 0; s < 3; ++s) EXPECT_EQ(q[k * 3 + s], result.points[k].samples[s].flowrate);
    const auto mean = readDoubles(f, "/flowrate/mean");
    const auto err = readDoubles(f, "/flowrate/stderr");
    const PointSummary s1 = summarize(result.points[1].samples, 2.0);
    EXPECT_EQ(mean[1], s1.flowrate.mean);
    EXPECT_EQ(err[1], s1.flowrate.stderror);
    const auto sweep = readDoubles(f, "/sweep/obstacle.diameter");
    EXPECT_TRUE(std::isnan(sweep[0]));
    EXPECT_EQ(sweep[1], 2.0);
    EXPECT_NEAR(readDoubles(f, "/aperture_over_d")[1], 1.3660254 / 0.317, 1e-6);
    readDoubles(f, "/band/density", &shape);
    EXPECT_EQ(shape, (std::vector<hsize_t>{2, 3, 20}));
    readDoubles(f, "/band/velocity", &shape);
    EXPECT_EQ(shape, (std::vector<hsize_t>{2, 3, 20}));
    EXPECT_EQ(readDoubles(f, "/band/J")[1], s1.hydrodynamicFlowrate);
    EXPECT_EQ(readDoubles(f, "/band/density_mean").size(), 2u);
    EXPECT_EQ(readDoubles(f, "/band/velocity_mean").size(), 2u);
    readDoubles(f, "/timing/wall_seconds", &shape);
    EXPECT_EQ(shape, (std::vector<hsize_t>{2, 3}));
    H5Fclose(f);
}

TEST_F(ResultsFileTest, AFailedWriteLeavesTheEarlierFileIntact) {
    const std::string path = (dir / "results.h5").string();
    { std::ofstream(path) << "earlier results"; }
    // The temporary name is a folder, so the HDF5 file cannot be created.
    fs::create_directories(path + ".partial/x");
    EXPECT_THROW(writeResults(path, experiment, result), std::runtime_error);
    std::ifstream in(path);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "earlier results");
}

// A link planted at the writer's temporary name (results.h5.partial) is
// replaced by the file, never written through.
TEST_F(ResultsFileTest, NoWriteGoesThroughALinkAtItsTemporaryName) {
    const std::string path = (dir / "results.h5").string();
    const fs::path victim = dir / "victim.txt";
    std::ofstream(victim) << "keep me";
    fs::create_symlink(victim, path + ".partial");
    writeResults(path, experiment, result);
    std::ifstream in(victim);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "keep me");
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path)));
    EXPECT_FALSE(fs::exists(fs::symlink_status(path + ".partial")));
    EXPECT_EQ(readResults(path).flowrateSamples[0], result.points[0].samples[0].flowrate);
}

std::vector<std::string> readStrings(hid_t file, const std::string& path) {
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    EXPECT_GE(set, 0) << path;
    const hid_t space = H5Dget_space(set);
    std::vector<char*> raw(H5Sget_simple_extent_npoints(space));
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data());
    std::vector<std::string> out(raw.begin(), raw.end());
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(set);
    return out;
}

std::string format(const char* pattern, double a, double b = 0.0) {
    char buf[128];
    std::snprintf(buf, sizeof buf, pattern, a, b);
    return buf;
}

// D (with the no-obstacle point) at the base H, and H at the base D: real
// runs, enough points for three-zone fits.
const char* kTinyUnionYaml = R"(
name: tiny-union
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep:
  union:
    - {parameter: obstacle.diameter, values: [none, 1.0, 1.3, 1.6, 1.9, 2.2, 2.5]}
    - {parameter: obstacle.height, values: [2, 3, 4]}
)";

class AnalysisFileTest : public ResultsFileTest {
protected:
    void SetUp() override {
        experiment = parseExperiment(kTinyUnionYaml, "tiny-union.yaml");
        result = runExperiment(experiment, {.jobs = 2, .progress = false});
    }
};

TEST_F(AnalysisFileTest, RecordsEachPointsUnionMemberAndValues) {
    const std::string path = (dir / "results.h5").string();
    writeResults(path, experiment, result);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const std::vector<std::string> member = readStrings(f, "/points/member");
    ASSERT_EQ(member.size(), 10u);
    for (int k = 0; k < 10; ++k) EXPECT_EQ(member[k], k < 7 ? "obstacle.diameter" : "obstacle.height") << k;
    const auto D = readDoubles(f, "/sweep/obstacle.diameter"), H = readDoubles(f, "/sweep/obstacle.height");
    EXPECT_TRUE(std::isnan(D[0]));
    EXPECT_TRUE(std::isnan(H[0]));  // no obstacle
    EXPECT_EQ(D[3], 1.6);
    EXPECT_EQ(H[3], 3.0);  // the base H at D's points
    EXPECT_EQ(D[8], 2.0);  // the base D at H's points
    EXPECT_EQ(H[8], 3.0);
    EXPECT_EQ(H[9], 4.0);
    H5Fclose(f);
}

TEST_F(AnalysisFileTest, AnalysisInTheFileIsWhatTheReportShows) {
    const std::string path = (dir / "results.h5").string();
    writeResults(path, experiment, result);
    const StoredResults stored = readResults(path);
    writeRunReport(stored, {}, dir.string());
    std::ifstream in(dir / "report.md");
    std::stringstream text;
    text << in.rdbuf();
    const std::string report = text.str();

    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    // One optimum over D (H held at 3 m), one over H (D held at 2 m).
    EXPECT_EQ(readStrings(f, "/analysis/optimum/parameter"),
              (std::vector<std::string>{"obstacle.diameter", "obstacle.height"}));
    EXPECT_EQ(readStrings(f, "/analysis/optimum/held"), (std::vector<std::string>{"H = 3 m", "D = 2 m"}));
    const auto best = readDoubles(f, "/analysis/optimum/flowrate"), bestErr = readDoubles(f, "/analysis/optimum/flowrate_stderr");
    const auto at = readDoubles(f, "/analysis/optimum/value"), atErr = readDoubles(f, "/analysis/optimum/value_stderr");
    const auto ad = readDoubles(f, "/analysis/optimum/aperture_over_d");
    const auto adErr = readDoubles(f, "/analysis/optimum/aperture_over_d_stderr");
    const auto none = readDoubles(f, "/analysis/optimum/none_flowrate");
    const auto noneErr = readDoubles(f, "/analysis/optimum/none_flowrate_stderr");
    const auto heldH = readDoubles(f, "/analysis/optimum/sweep/obstacle.height");
    ASSERT_EQ(best.size(), 2u);
    EXPECT_EQ(heldH[0], 3.0);
    EXPECT_TRUE(std::isnan(heldH[1]));  // the optimised one
    const auto mean = readDoubles(f, "/flowrate/mean"), err = readDoubles(f, "/flowrate/stderr");
    for (int g = 0; g < 2; ++g) {
        EXPECT_TRUE(std::isfinite(best[g]) && bestErr[g] > 0.0) << g;
        EXPECT_EQ(none[g], mean[0]);  // the no-obstacle point of D's scan serves both
        EXPECT_EQ(noneErr[g], err[0]);
        for (const std::string& shown : {format("%.2f +- %.2f", best[g], bestErr[g]),
                                         format("%.3f +- %.3f", at[g], atErr[g]),
                                         format("%.2f +- %.2f", ad[g], adErr[g]),
                                         format("%.2f +- %.2f", none[g], noneErr[g])})
            EXPECT_NE(report.find(shown), std::string::npos) << shown << "\n" << report;
    }
    // Zone breakpoints against D (six obstacle points) and the critical density.
    const auto breaks = readDoubles(f, "/analysis/zones/obstacle.diameter/velocity/breakpoints");
    const auto breakErr = readDoubles(f, "/analysis/zones/obstacle.diameter/velocity/breakpoint_stderr");
    const auto breakResolved = readDoubles(f, "/analysis/zones/obstacle.diameter/velocity/breakpoint_resolved");
    ASSERT_EQ(breaks.size(), 2u);
    ASSERT_EQ(breakResolved.size(), 2u);
    EXPECT_LT(breaks[0], breaks[1]);
    // An unresolved breakpoint shows no error: it would be a distance to the end of the data.
    for (int j = 0; j < 2; ++j) {
        const std::string shown = breakResolved[j] == 1.0 ? format("%.3f +- %.3f", breaks[j], breakErr[j])
                                                          : format("%.3f (not resolved)", breaks[j]);
        EXPECT_NE(report.find(shown), std::string::npos) << shown << "\n" << report;
    }
    const auto rhoC = readDoubles(f, "/analysis/velocity_density/critical_density");
    const auto rhoCErr = readDoubles(f, "/analysis/velocity_density/critical_density_stderr");
    const auto rhoCResolved = readDoubles(f, "/analysis/velocity_density/critical_density_resolved");
    ASSERT_EQ(rhoC.size(), 1u);
    ASSERT_EQ(rhoCResolved.size(), 1u);
    if (rhoCResolved[0] == 1.0)
        EXPECT_NE(report.find("rho_c = " + format("%.3f +- %.3f", rhoC[0], rhoCErr[0])), std::string::npos) << report;
    else
        EXPECT_NE(report.find("rho_c is not resolved. The best break, at " + format("%.3f", rhoC[0])),
                  std::string::npos) << report;
    H5Fclose(f);

    // The same numbers as the analysis made afresh from the file.
    const ResultsAnalysis fresh = analyzeResults(stored);
    ASSERT_EQ(fresh.optima.size(), 2u);
    EXPECT_EQ(fresh.optima[0].best, best[0]);
    EXPECT_EQ(fresh.optima[1].locationError, atErr[1]);
    EXPECT_EQ(fresh.velocityDensity.fit.breakpoints[0], rhoC[0]);
}

}  // namespace
}  // namespace hopperlab
