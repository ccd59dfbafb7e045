#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ResultsFile.h"
#include "Statistics.h"
#include "TinyExperiment.h"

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
        dir = fs::temp_directory_path() / ("hopperlab-results-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        experiment = testing::tinyExperiment();
        result = runExperiment(experiment, {2, false});
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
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

}  // namespace
}  // namespace hopperlab
