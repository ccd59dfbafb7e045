#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "MadeUpResults.h"
#include "results/ResultsFile.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

// results.h5 as netCDF-4 / xarray readers need it (experiments/README.md, "Results file"):
// every dimension of every dataset attached to a dimension scale, counts
// and flags as integers, every text a variable-length UTF-8 string, the
// swept values as coordinates. Checked with the HDF5 C API (H5DS*), and
// once with xarray itself where Debian's python3-xarray is installed.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;
using namespace testing;

struct Found {
    std::map<std::string, std::vector<std::string>> dimensions;  // dataset -> scale name per dimension
    std::map<std::string, H5T_class_t> types;
    std::set<std::string> scales;
    // Datasets of numbers with at least one value, and those of them whose
    // chunks carry HDF5's Fletcher32 checksum.
    std::set<std::string> numbersWithData, checksummed;
    std::vector<std::string> badText;  // datasets or attributes holding text that is not vlen UTF-8
    std::vector<std::string> withoutLongName;  // datasets without CF's long_name
};

bool isUtf8Vlen(hid_t type) {
    return H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0 && H5Tget_cset(type) == H5T_CSET_UTF8;
}

herr_t checkAttribute(hid_t object, const char* name, const H5A_info_t*, void* data) {
    auto& found = *static_cast<std::pair<Found*, std::string>*>(data);
    // The dimension-scale attributes are the HDF5 library's, fixed-length by its specification.
    const std::string attribute = name;
    if (attribute == "CLASS" || attribute == "NAME" || attribute == "REFERENCE_LIST" || attribute == "DIMENSION_LIST")
        return 0;
    const hid_t a = H5Aopen(object, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    if (H5Tget_class(type) == H5T_STRING && !isUtf8Vlen(type))
        found.first->badText.push_back(found.second + "@" + name);
    H5Tclose(type);
    H5Aclose(a);
    return 0;
}

herr_t visit(hid_t file, const char* name, const H5O_info_t* info, void* data) {
    Found& found = *static_cast<Found*>(data);
    const std::string path = std::string("/") + (std::string(name) == "." ? "" : name);
    const hid_t object = H5Oopen(file, name, H5P_DEFAULT);
    std::pair<Found*, std::string> where{&found, path};
    H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, checkAttribute, &where);
    if (info->type == H5O_TYPE_DATASET) {
        if (H5Aexists(object, "long_name") <= 0) found.withoutLongName.push_back(path);
        const hid_t type = H5Dget_type(object);
        found.types[path] = H5Tget_class(type);
        if (H5Tget_class(type) == H5T_STRING && !isUtf8Vlen(type)) found.badText.push_back(path);
        H5Tclose(type);
        if (H5DSis_scale(object) > 0) found.scales.insert(path);
        const hid_t space = H5Dget_space(object);
        const int rank = H5Sget_simple_extent_ndims(space);
        if (found.types[path] != H5T_STRING && rank > 0 && H5Sget_simple_extent_npoints(space) > 0)
            found.numbersWithData.insert(path);
        H5Sclose(space);
        const hid_t dcpl = H5Dget_create_plist(object);
        unsigned flags = 0;
        std::size_t n = 0;
        if (H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n, nullptr, 0, nullptr, nullptr) >= 0)
            found.checksummed.insert(path);
        H5Pclose(dcpl);
        std::vector<std::string> names;
        for (int i = 0; i < rank; ++i) {
            std::string scaleName = "<none>";
            if (H5DSis_scale(object) > 0 && rank == 1) {
                char text[256] = {};
                H5DSget_scale_name(object, text, sizeof text);
                scaleName = text;
            } else {
                H5DSiterate_scales(
                    object, unsigned(i), nullptr,
                    [](hid_t, unsigned, hid_t scale, void* out) -> herr_t {
                        char text[256] = {};
                        H5DSget_scale_name(scale, text, sizeof text);
                        *static_cast<std::string*>(out) = text;
                        return 1;
                    },
                    &scaleName);
            }
            names.push_back(scaleName);
        }
        found.dimensions[path] = names;
    }
    H5Oclose(object);
    return 0;
}

Found walk(const fs::path& file) {
    Found found;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << file;
    H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, visit, &found, H5O_INFO_BASIC);
    H5Fclose(f);
    return found;
}

class ResultsLayout : public ::testing::Test {
protected:
    void SetUp() override {
        writeResults((dir / "results.h5").string(), tinyExperiment(), madeUpResult(tinyExperiment()));
        found = walk(dir / "results.h5");
    }
    testing::ScratchFolder dir{"layout"};
    Found found;
};

TEST_F(ResultsLayout, EveryDimensionOfEveryDatasetHasAScale) {
    ASSERT_GT(found.dimensions.size(), 40u);
    for (const auto& [path, names] : found.dimensions)
        for (std::size_t i = 0; i < names.size(); ++i) EXPECT_NE(names[i], "<none>") << path << " dimension " << i;
}

TEST_F(ResultsLayout, ThePointSampleAndSnapshotAxesAreNamed) {
    for (const char* scale : {"/point", "/sample", "/snapshot"}) EXPECT_TRUE(found.scales.count(scale)) << scale;
    const std::map<std::string, std::vector<std::string>> expected = {
        {"/flowrate/samples", {"point", "sample"}},
        {"/flowrate/mean", {"point"}},
        {"/band/density", {"point", "sample", "snapshot"}},
        {"/band/velocity", {"point", "sample", "snapshot"}},
        {"/samples/refills", {"point", "sample", "snapshot"}},
        {"/samples/seed", {"point", "sample"}},
        {"/samples/failure", {"point", "sample"}},
        {"/aperture", {"point"}},
        {"/analysis/optimum/flowrate", {"row"}},
    };
    for (const auto& [path, names] : expected) {
        ASSERT_TRUE(found.dimensions.count(path)) << path;
        EXPECT_EQ(found.dimensions.at(path), names) << path;
    }
}

TEST_F(ResultsLayout, CountsAndFlagsAreIntegersAndTextIsUtf8) {
    for (const char* path : {"/flowrate/valid_samples", "/samples/failed", "/samples/refills", "/samples/seed",
                             "/point", "/sample", "/analysis/optimum/beats_none", "/analysis/optimum/interior",
                             "/analysis/optimum/points"}) {
        ASSERT_TRUE(found.types.count(path)) << path;
        EXPECT_EQ(found.types.at(path), H5T_INTEGER) << path;
    }
    EXPECT_EQ(found.types.at("/snapshot"), H5T_FLOAT);
    EXPECT_TRUE(found.badText.empty()) << found.badText.size() << " texts not UTF-8 vlen, e.g. " << found.badText[0];
    // The root's counts too.
    const hid_t f = H5Fopen((dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    for (const char* name : {"samples", "jobs", "complete", "format_version"}) {
        const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
        ASSERT_GE(a, 0) << name;
        const hid_t type = H5Aget_type(a);
        EXPECT_EQ(H5Tget_class(type), H5T_INTEGER) << name;
        H5Tclose(type);
        H5Aclose(a);
    }
    H5Fclose(f);
}

// A text attribute of the dataset at `path`, or "<missing>".
std::string textAttribute(const fs::path& file, const char* path, const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t set = H5Dopen2(f, path, H5P_DEFAULT);
    std::string value = "<missing>";
    if (set >= 0 && H5Aexists(set, name) > 0) {
        const hid_t a = H5Aopen(set, name, H5P_DEFAULT);
        const hid_t type = H5Aget_type(a);
        char* text = nullptr;
        if (H5Aread(a, type, &text) >= 0 && text) value = text;
        H5free_memory(text);
        H5Tclose(type);
        H5Aclose(a);
    }
    if (set >= 0) H5Dclose(set);
    H5Fclose(f);
    return value;
}

std::vector<double> doublesAt(const fs::path& file, const char* path) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t set = H5Dopen2(f, path, H5P_DEFAULT);
    std::vector<double> v;
    if (set >= 0) {
        const hid_t space = H5Dget_space(set);
        v.resize(std::size_t(H5Sget_simple_extent_npoints(space)));
        H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(set);
    }
    H5Fclose(f);
    return v;
}

// Each swept parameter is a coordinate (CF `coordinates`) of every dataset
// over the points, in each group, with its real unit and axis label.
TEST_F(ResultsLayout, TheSweptValuesAreCoordinatesOfEveryDatasetOverThePoints) {
    const fs::path file = dir / "results.h5";
    EXPECT_EQ(textAttribute(file, "/sweep/obstacle.diameter", "units"), "m");
    EXPECT_EQ(textAttribute(file, "/sweep/obstacle.diameter", "long_name"), "obstacle diameter D");
    for (const char* path : {"/flowrate/mean", "/flowrate/samples", "/band/density", "/samples/seed",
                             "/points/label", "/timing/wall_seconds", "/aperture", "/dt"})
        EXPECT_EQ(textAttribute(file, path, "coordinates"), "obstacle.diameter") << path;
    // Not over the points: no coordinates.
    // (The sweep's own dimension, `point`, is checked through xarray below:
    // H5Ovisit meets the linked dataset under one of its names only.)
    for (const char* path : {"/point", "/snapshot", "/analysis/optimum/flowrate"})
        EXPECT_EQ(textAttribute(file, path, "coordinates"), "<missing>") << path;
    // The same values in each group (a link to /sweep's, NaN for no obstacle).
    const std::vector<double> sweep = doublesAt(file, "/sweep/obstacle.diameter");
    ASSERT_EQ(sweep.size(), 2u);
    EXPECT_TRUE(std::isnan(sweep[0]));
    EXPECT_EQ(sweep[1], 2.0);
    for (const char* path : {"/obstacle.diameter", "/flowrate/obstacle.diameter", "/band/obstacle.diameter",
                             "/samples/obstacle.diameter", "/timing/obstacle.diameter", "/points/obstacle.diameter"}) {
        const std::vector<double> v = doublesAt(file, path);
        ASSERT_EQ(v.size(), 2u) << path;
        EXPECT_TRUE(std::isnan(v[0])) << path;
        EXPECT_EQ(v[1], 2.0) << path;
    }
    EXPECT_TRUE(found.withoutLongName.empty()) << found.withoutLongName.size() << " without long_name, e.g. "
                                                << found.withoutLongName[0];
    EXPECT_EQ(textAttribute(file, "/flowrate/mean", "long_name"), "mean flowrate over the valid samples");
}

// What the documentation's xarray lines do, done by Debian's python3-xarray
// (skipped where it or python3-h5netcdf is missing).
TEST_F(ResultsLayout, XarrayOpensEachGroupWithTheSweptValuesAsCoordinates) {
    if (std::system("/usr/bin/python3 -c 'import xarray, h5netcdf' >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "python3-xarray and python3-h5netcdf are not installed";
    const fs::path script = dir / "open.py";
    std::ofstream(script) << R"(import sys, math, xarray as xr
f = sys.argv[1]
q = xr.open_dataset(f, engine="h5netcdf", group="flowrate")
assert "obstacle.diameter" in q.coords, q
d = q["obstacle.diameter"].values
assert math.isnan(d[0]) and d[1] == 2.0, d
assert q["obstacle.diameter"].dims == ("point",), q["obstacle.diameter"].dims
assert q["mean"].sel(point=q["obstacle.diameter"] == 2.0).size == 1
assert q["mean"].attrs["units"] == "1/s" and q["obstacle.diameter"].attrs["units"] == "m"
for group in [None, "band", "samples", "timing", "points"]:
    g = xr.open_dataset(f, engine="h5netcdf", group=group)
    assert "obstacle.diameter" in g.coords, (group, g)
labels = xr.open_dataset(f, engine="h5netcdf", group="points")["label"].values
assert all(isinstance(s, str) for s in labels), labels
print("ok")
)";
    const std::string command = "/usr/bin/python3 " + script.string() + " " + (dir / "results.h5").string() + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    EXPECT_EQ(pclose(pipe), 0) << out;
    EXPECT_EQ(out, "ok\n");
}

// Format 3: a flipped bit in a dataset's numbers is a read error
// (hardening/ResultsIntegrityTest.cpp), not a number.
TEST_F(ResultsLayout, EveryDatasetOfNumbersCarriesAChecksum) {
    ASSERT_GT(found.numbersWithData.size(), 30u);
    for (const std::string& path : found.numbersWithData) EXPECT_TRUE(found.checksummed.count(path)) << path;
    const hid_t f = H5Fopen((dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    long long version = 0;
    const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_LLONG, &version);
    H5Aclose(a);
    H5Fclose(f);
    EXPECT_EQ(version, kResultsFormatVersion);
    EXPECT_EQ(version, 3);
}

}  // namespace
}  // namespace hopperlab
