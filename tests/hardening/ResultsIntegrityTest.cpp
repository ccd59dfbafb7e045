// A results file is what it claims to be (README.md, "Hostile input"):
// every command that reads results.h5 (export, plot, factorial) refuses,
// with exit code 2 and one line naming the file and what is wrong, a file
// whose bytes changed (a dataset's checksum), of an unknown format, not
// finished, with a dataset missing, mis-shaped or of the wrong type, or
// that is another file altogether (optimize.h5, any HDF5 file). And
// writing one never goes through a link planted at its temporary name.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// 2 points x 2 samples of 120 discs: about a second.
const char* kRun = R"(
name: integrity
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
)";

class ResultsIntegrity : public ::testing::Test {
protected:
    void SetUp() override {
        yaml = (dir / "run.yaml").string();
        std::ofstream(yaml) << kRun;
        results = (dir / "out" / "results.h5").string();
    }
    Outcome run() const {
        return runHopperlab({"run", yaml, "--out", (dir / "out").string(), "--quiet", "--jobs", "2"});
    }
    // What `export` says of the file: exit code 2 and one line.
    std::string exportRefusal() const {
        const Outcome o = runHopperlab({"export", results});
        EXPECT_EQ(o.exitCode, 2) << o.err;
        EXPECT_TRUE(o.out.empty()) << o.out.substr(0, 200);
        return o.err;
    }
    ScratchFolder dir{"integrity"};
    std::string yaml, results;
};

// The file offset of a dataset's first chunk of raw data.
haddr_t firstChunkAddress(const std::string& file, const char* dataset) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t offset[3] = {};
    unsigned mask = 0;
    haddr_t address = HADDR_UNDEF;
    hsize_t size = 0;
    EXPECT_GE(H5Dget_chunk_info(d, space, 0, offset, &mask, &address, &size), 0) << dataset << " is not chunked";
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return address;
}

void flipByte(const std::string& file, std::uint64_t at) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(std::streamoff(at));
    const char c = char(f.get());
    f.seekp(std::streamoff(at));
    f.put(char(c ^ 0x5a));
}

// Runs `edit` on the open file (read-write).
template <class Edit>
void editFile(const std::string& file, Edit edit) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0) << file;
    edit(f);
    H5Fclose(f);
}

void setIntegerAttribute(hid_t file, const char* name, long long value) {
    if (H5Aexists(file, name) > 0) H5Adelete(file, name);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(file, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, &value);
    H5Aclose(a);
    H5Sclose(space);
}

// Replaces the dataset at `path` by one of `type` and `n` elements.
void replaceDataset(hid_t file, const char* path, hid_t type, hsize_t n) {
    ASSERT_GE(H5Ldelete(file, path, H5P_DEFAULT), 0) << path;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(file, path, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(d, 0) << path;
    H5Dclose(d);
    H5Sclose(space);
}

TEST_F(ResultsIntegrity, AFlippedByteInADatasetIsAChecksumErrorNamingTheFileAndTheDataset) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string intact = readFile(results);
    for (const char* dataset : {"/band/density", "/flowrate/samples", "/samples/seed"}) {
        { std::ofstream(results, std::ios::binary) << intact; }
        flipByte(results, firstChunkAddress(results, dataset) + 5);
        EXPECT_EQ(exportRefusal(),
                  "error: cannot read " + results + ": " + dataset + ": checksum mismatch (the file is damaged)\n");
        const Outcome plot = runHopperlab({"plot", results, "--out", (dir / "plots").string()});
        EXPECT_EQ(plot.exitCode, 2) << plot.err;
        EXPECT_NE(plot.err.find(results + ": " + dataset + ": checksum mismatch"), std::string::npos) << plot.err;
    }
}

TEST_F(ResultsIntegrity, AFormatVersionThisBuildDoesNotKnowIsRefusedNamingIt) {
    ASSERT_EQ(run().exitCode, 0);
    editFile(results, [](hid_t f) { setIntegerAttribute(f, "format_version", 9); });
    EXPECT_EQ(exportRefusal(), "error: " + results +
                                   ": format_version 9 is not one this hopperlab reads (it reads 2 to 3 and format "
                                   "1, which has no format_version; a newer hopperlab may read it)\n");
    // Format 2 has the same paths and types: still read.
    editFile(results, [](hid_t f) { setIntegerAttribute(f, "format_version", 2); });
    EXPECT_EQ(runHopperlab({"export", results}).exitCode, 0);
}

TEST_F(ResultsIntegrity, AFileThatWasNotFinishedIsRefused) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string message = "error: " + results +
                                ": not a complete hopperlab results file (no root attribute 'complete' = 1: the run "
                                "that wrote it did not finish)\n";
    editFile(results, [](hid_t f) { setIntegerAttribute(f, "complete", 0); });
    EXPECT_EQ(exportRefusal(), message);
    editFile(results, [](hid_t f) { H5Adelete(f, "complete"); });
    EXPECT_EQ(exportRefusal(), message);
}

TEST_F(ResultsIntegrity, AMissingOrMisShapedDatasetIsNamed) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string intact = readFile(results);
    editFile(results, [](hid_t f) { H5Ldelete(f, "/band/J", H5P_DEFAULT); });
    EXPECT_EQ(exportRefusal(), "error: cannot read " + results +
                                   ": /band/J: missing (an incomplete file, or not a hopperlab results file)\n");
    { std::ofstream(results, std::ios::binary) << intact; }
    editFile(results, [](hid_t f) { replaceDataset(f, "/flowrate/mean", H5T_IEEE_F64LE, 3); });
    EXPECT_EQ(exportRefusal(), "error: cannot read " + results +
                                   ": /flowrate/mean: shape [3], expected [2] (from the points, samples and "
                                   "snapshots of the stored experiment)\n");
}

// A command that only reads says "cannot read" and names the file (it said
// "HDF5: cannot write /flowrate/stderr").
TEST_F(ResultsIntegrity, ADatasetOfTheWrongTypeIsACannotReadNamingTheFile) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string intact = readFile(results);
    editFile(results, [](hid_t f) {
        const hid_t text = H5Tcopy(H5T_C_S1);
        H5Tset_size(text, H5T_VARIABLE);
        replaceDataset(f, "/flowrate/stderr", text, 2);
        H5Tclose(text);
    });
    EXPECT_EQ(exportRefusal(), "error: cannot read " + results + ": /flowrate/stderr: holds text, expected numbers\n");
    { std::ofstream(results, std::ios::binary) << intact; }
    editFile(results, [](hid_t f) {
        H5Ldelete(f, "/samples/failure", H5P_DEFAULT);
        const hsize_t dims[2] = {2, 2};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        H5Dclose(H5Dcreate2(f, "/samples/failure", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
        H5Sclose(space);
    });
    EXPECT_EQ(exportRefusal(), "error: cannot read " + results +
                                   ": /samples/failure: holds floating-point numbers, expected variable-length text\n");
}

TEST_F(ResultsIntegrity, AnOptimizeFileOrAnyOtherHdf5FileIsNamedForWhatItIs) {
    const std::string search = (dir / "search").string();
    const Outcome o = runHopperlab({"optimize", yaml, "--budget", "12", "--samples-per-point", "2", "--duration", "2",
                                    "--jobs", "2", "--quiet", "--out", search});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    const std::string optimize = search + "/optimize.h5";
    for (const char* command : {"export", "plot"}) {
        const Outcome refused = runHopperlab({command, optimize, "--out", (dir / "elsewhere").string()});
        EXPECT_EQ(refused.exitCode, 2) << command;
        EXPECT_EQ(refused.err,
                  "error: " + optimize + ": is an optimize file written by hopperlab optimize, not a run's results file\n")
            << command;
    }
    const std::string plain = (dir / "plain.h5").string();
    H5Fclose(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    results = plain;
    EXPECT_EQ(exportRefusal(),
              "error: " + plain + ": is not a hopperlab results file (it has no root attribute 'experiment')\n");
}

// A link planted where `run` writes its temporary file, results.h5.partial,
// is replaced, never written through.
TEST_F(ResultsIntegrity, ALinkAtTheTemporaryNameIsNeverWrittenThrough) {
    fs::create_directories(dir / "out");
    const fs::path victim = dir / "victim.txt";
    std::ofstream(victim) << "keep me";
    fs::create_symlink(victim, results + ".partial");
    ASSERT_EQ(run().exitCode, 0);
    EXPECT_EQ(readFile(victim.string()), "keep me");
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(results)));
    EXPECT_FALSE(fs::exists(fs::symlink_status(results + ".partial")));
    EXPECT_EQ(runHopperlab({"export", results}).exitCode, 0);
}

}  // namespace
}  // namespace hopperlab::testing
