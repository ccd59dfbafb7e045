// Replays every hostile experiment of tests/bad_inputs/ through the real
// binary, in the style of LAMMPS's YAML-driven reference tests: one driver,
// one table (expected.txt) of the exact first stderr line and exit code.
// Nothing may be written: no results.h5, not even the --out folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kCasesDir = fs::path(HOPPERLAB_SOURCE_DIR) / "tests" / "bad_inputs";

struct BadInput {
    std::string file;      // NN_name.yaml
    std::string setup;     // "-", or what the driver prepares (see prepare())
    int exitCode = 0;
    std::string expected;  // the first stderr line; {out} is the --out folder
};

// ctest and gtest name a case by its file, not by its bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.file; }

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<BadInput> loadTable() {
    std::vector<BadInput> rows;
    std::ifstream in(kCasesDir / "expected.txt");
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::size_t start = 0;
        for (int k = 0; k < 3; ++k) {
            const auto bar = line.find(" | ", start);
            cells.push_back(trim(line.substr(start, bar - start)));
            start = bar == std::string::npos ? line.size() : bar + 3;
        }
        rows.push_back({cells[0], cells[1], std::stoi(cells[2]), line.substr(start)});
    }
    return rows;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    return s;
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

class BadInputs : public ::testing::TestWithParam<BadInput> {
protected:

    // Where the case's file lives, after making what `setup` asks for.
    fs::path prepare(const BadInput& c, fs::path& out) {
        out = scratch / "out";
        if (c.setup == "out-is-a-file") std::ofstream(out) << "a file, not a folder\n";
        if (c.setup == "out-under-a-file") {
            std::ofstream(scratch / "blocker") << "a file, not a folder\n";
            out = scratch / "blocker" / "out";
        }
        if (c.setup == "generate-huge-file") {
            std::ofstream f(scratch / c.file, std::ios::binary);
            f << "name: huge\n" << std::string((1 << 20) - 10, '#') << "\n";
            return scratch;
        }
        if (c.setup == "generate-deep-nesting") {
            std::ofstream(scratch / c.file) << "name: " << std::string(100000, '[') << std::string(100000, ']') << "\n";
            return scratch;
        }
        return kCasesDir;
    }
    ScratchFolder scratch{"bad"};
};

TEST_P(BadInputs, StopsWithTheExactMessageAndWritesNothing) {
    const BadInput& c = GetParam();
    fs::path out;
    const fs::path where = prepare(c, out);
    const bool outCase = c.setup.rfind("out-", 0) == 0;
    const std::string expected = replaceAll(c.expected, "{out}", out.string());

    Launch inCases;
    inCases.workingDir = where.string();
    const Outcome run = runHopperlab({"run", c.file, "--out", out.string(), "--quiet"}, inCases);
    EXPECT_EQ(run.exitCode, c.exitCode) << run.err;
    EXPECT_EQ(firstLine(run.err), expected);
    EXPECT_EQ(run.out, "");
    EXPECT_FALSE(fs::exists(out / "results.h5"));
    if (!outCase) {
        EXPECT_FALSE(fs::exists(out)) << "the output folder was created for bad input";
    }

    if (outCase) return;  // check writes nothing, so its folder cannot fail
    const Outcome check = runHopperlab({"check", c.file}, inCases);
    EXPECT_EQ(check.exitCode, c.exitCode) << check.err;
    EXPECT_EQ(firstLine(check.err), expected);
}

std::string caseName(const ::testing::TestParamInfo<BadInput>& info) {
    std::string name = info.param.file.substr(0, info.param.file.find('.'));
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputs, ::testing::ValuesIn(loadTable()), caseName);

TEST(BadInputTable, ListsEveryFileAndAtLeastForty) {
    const std::vector<BadInput> rows = loadTable();
    EXPECT_GE(rows.size(), 40u);
    std::set<std::string> listed;
    for (const BadInput& r : rows) {
        EXPECT_TRUE(listed.insert(r.file).second) << r.file << " is listed twice";
        EXPECT_EQ(r.exitCode, 2) << r.file;
        const bool present = fs::exists(kCasesDir / r.file);
        const bool absentOnPurpose = r.setup.rfind("generate-", 0) == 0 || r.file.find("missing") != std::string::npos;
        EXPECT_NE(present, absentOnPurpose) << r.file;
    }
    for (const auto& entry : fs::directory_iterator(kCasesDir)) {
        if (entry.path().extension() != ".yaml") continue;
        EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path() << " has no row in expected.txt";
    }
}

}  // namespace
}  // namespace hopperlab::testing
