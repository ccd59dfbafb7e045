// Points without a valid sample never crash a figure, an analysis or the
// report: they are named there. A run in which every sample failed exits 1
// and writes nothing; no thread count aborts the process.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// gravity 1e6 m/s^2 overlaps the discs at once: every sample there fails.
const char* kAllFail = R"(
name: all-fail
scene:
  particles: {count: 120}
  gravity: 1e6
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: hopper.angle, values: [20, 30]}
outputs:
  plots: [{type: band_vs_parameter, x: hopper.angle}]
)";
// One point that flows, one that fails; every kind of plot that can be asked.
const char* kHalfFail = R"(
name: half-fail
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: gravity, values: [9.81, 1e6]}
outputs:
  plots:
    - {type: band_vs_parameter, x: gravity}
    - {type: flowrate_vs_parameter, x: gravity}
    - {type: velocity_density}
)";

class FailedSamples : public ::testing::Test {
protected:
    void SetUp() override {
        out = dir / "out";
    }
    std::string write(const char* text) {
        const std::string path = (dir / "experiment.yaml").string();
        std::ofstream(path) << text;
        return path;
    }
    ScratchFolder dir{"failed"};
    fs::path out;
};

// Overwrites a [n] or [n*m...] dataset of doubles with NaN.
void fillWithNaN(const std::string& file, const char* dataset) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0) << file;
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    ASSERT_GE(d, 0) << dataset;
    const hid_t space = H5Dget_space(d);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    const std::vector<double> nan(std::size_t(n), NAN);
    EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, nan.data()), 0);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
}

TEST_F(FailedSamples, ARunWhereEverySampleFailedExitsOneAndWritesNothing) {
    const Outcome o = runHopperlab({"run", write(kAllFail), "--out", out.string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 1) << o.err;
    EXPECT_NE(o.err.find("error: every sample failed: hopper.angle = 20, sample 0: overlap"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("; nothing written to " + out.string() + "\n"), std::string::npos) << o.err;
    EXPECT_NE(o.out.find("0 (2 failed)"), std::string::npos) << o.out;  // the table still says what happened
    EXPECT_FALSE(fs::exists(out / "results.h5"));
    EXPECT_FALSE(fs::exists(out / "results.h5.journal"));
    EXPECT_FALSE(fs::exists(out / "report.md"));
}

TEST_F(FailedSamples, PointsWithoutAValidSampleAreNamedOnTheFiguresAndInTheReport) {
    const Outcome o = runHopperlab({"run", write(kHalfFail), "--out", out.string(), "--quiet"});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    for (const char* f : {"band_vs_gravity_velocity.png", "band_vs_gravity_density.png", "band_vs_gravity_flowrate.png",
                          "flowrate_vs_gravity.png", "velocity_density.png"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    const std::string report = readFile((out / "report.md").string());
    EXPECT_NE(report.find("## Points without a valid sample\n\nno valid sample at 1 of 2 points"), std::string::npos)
        << report;
    EXPECT_NE(report.find("- g = 1e+06 m/s^2"), std::string::npos) << report;
}

TEST_F(FailedSamples, PlotOfAFileWithNoValidFlowrateDrawsAndSaysSo) {
    ASSERT_EQ(runHopperlab({"run", write(kHalfFail), "--out", out.string(), "--quiet"}).exitCode, 0);
    const std::string results = (out / "results.h5").string();
    for (const char* d : {"/flowrate/mean", "/flowrate/stderr", "/flowrate/samples", "/band/density", "/band/velocity",
                          "/band/density_mean", "/band/velocity_mean", "/band/J"})
        fillWithNaN(results, d);
    const Outcome p = runHopperlab({"plot", results, "--out", (dir / "again").string()});
    EXPECT_EQ(p.exitCode, 0) << p.err;
    EXPECT_TRUE(fs::exists(dir / "again" / "band_vs_gravity_flowrate.png")) << p.out;
    const std::string report = readFile((dir / "again" / "report.md").string());
    EXPECT_NE(report.find("no valid sample at any point"), std::string::npos) << report;
}

TEST_F(FailedSamples, AnyThreadCountRunsCappedAtFourPerCore) {
    const Outcome o = runHopperlab({"run", write(kHalfFail), "--out", out.string(), "--jobs", "65536"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_NE(o.err.find("note: --jobs 65536: running "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(" per core on the "), std::string::npos) << o.err;
    // No more threads than the 4 samples that can run at once.
    EXPECT_NE(o.err.find("2 point(s) x 2 sample(s) of 2.5 s on "), std::string::npos) << o.err;
    const std::size_t at = o.err.find(" of 2.5 s on ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_LE(std::atoi(o.err.c_str() + at + 13), 4) << o.err;
    const Outcome check = runHopperlab({"check", write(kHalfFail), "--jobs", "65536"});
    EXPECT_EQ(check.exitCode, 0) << check.err;
}

}  // namespace
}  // namespace hopperlab::testing
