#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <filesystem>
#include <map>
#include <set>

#include "MadeUpResults.h"
#include "results/ResultsFile.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

// results.h5 as netCDF-4 / xarray readers need it (experiments/README.md, "Results file"):
// every dimension of every dataset attached to a dimension scale, counts
// and flags as integers, every text a variable-length UTF-8 string. Checked
// with the HDF5 C API (H5DS*), so CI needs no Python.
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
        {"/sweep/obstacle.diameter", {"point"}},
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
