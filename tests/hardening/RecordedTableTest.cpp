// `hopperlab factorial --recorded TABLE`: an earlier summary's factorial.csv
// stands in for scans no longer at hand. A table that cannot be read or
// does not parse stops the command with exit 2, one line naming the file
// and the line, and nothing written; a scan given replaces its cell's row;
// the table alone redraws the summary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "TinyScan.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const std::string kScan = tinyScanYaml("scan");

class RecordedTable : public ::testing::Test {
protected:
    ScratchFolder dir{"recorded"};
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream((dir / name).string()) << text;
        return (dir / name).string();
    }
};

TEST_F(RecordedTable, ABadTableStopsTheSummaryAndAScanReplacesItsRow) {
    const std::string yaml = write("scan.yaml", kScan);
    const std::string scan = (dir / "scan" / "results.h5").string();
    ASSERT_EQ(runHopperlab({"run", yaml, "--out", (dir / "scan").string(), "--quiet"}).exitCode, 0);
    const Outcome first = runHopperlab({"factorial", scan, "--out", (dir / "first").string()});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const std::string table = readFile((dir / "first" / "factorial.csv").string());
    ASSERT_NE(table.find("\n"), std::string::npos);

    // The scan given replaces the table's row of its cell: the same table again.
    const Outcome again = runHopperlab(
        {"factorial", scan, "--recorded", (dir / "first" / "factorial.csv").string(), "--out", (dir / "again").string()});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("0 cell(s) from 1 recorded table(s), 1 replaced by the scans given"), std::string::npos)
        << again.out;
    EXPECT_EQ(readFile((dir / "again" / "factorial.csv").string()), table);

    // A row whose refill is no refill's word: exit 2, the file and line named, nothing written.
    std::string bad = table;
    bad.replace(bad.find(",keep,"), 6, ",kept,");
    const std::string badTable = write("bad.csv", bad);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"factorial", scan, "--recorded", badTable, "--out", (dir / "bad").string()},
          std::vector<std::string>{"factorial", scan, "--recorded", (dir / "none.csv").string(), "--out",
                                   (dir / "bad").string()},
          std::vector<std::string>{"factorial", scan, "--recorded", yaml, "--out", (dir / "bad").string()}}) {
        const Outcome o = runHopperlab(args);
        EXPECT_EQ(o.exitCode, 2) << args[3] << "\n" << o.err;
        EXPECT_EQ(o.err.rfind("error: " + args[3] + ": ", 0), 0u) << o.err;
        EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << "one line:\n" << o.err;
        EXPECT_FALSE(fs::exists(dir / "bad" / "factorial.md"));
    }
    EXPECT_NE(runHopperlab({"factorial", scan, "--recorded", badTable, "--out", (dir / "bad").string()})
                  .err.find(badTable + ": line 2: refill: 'kept' is not a value of it"),
              std::string::npos);
}

// With no scan, the recorded table alone gives the same table again; with
// neither a scan nor a table there is nothing to summarise: exit 2.
TEST_F(RecordedTable, TheTableAloneRedrawsTheSummaryAndNothingIsRefused) {
    const std::string yaml = write("scan.yaml", kScan);
    const std::string scan = (dir / "scan" / "results.h5").string();
    ASSERT_EQ(runHopperlab({"run", yaml, "--out", (dir / "scan").string(), "--quiet"}).exitCode, 0);
    ASSERT_EQ(runHopperlab({"factorial", scan, "--out", (dir / "first").string()}).exitCode, 0);
    const std::string table = readFile((dir / "first" / "factorial.csv").string());

    const Outcome alone = runHopperlab(
        {"factorial", "--recorded", (dir / "first" / "factorial.csv").string(), "--out", (dir / "alone").string()});
    ASSERT_EQ(alone.exitCode, 0) << alone.err;
    EXPECT_NE(alone.out.find("1 cell(s) from 1 recorded table(s), 0 replaced"), std::string::npos) << alone.out;
    EXPECT_EQ(readFile((dir / "alone" / "factorial.csv").string()), table);

    const Outcome nothing = runHopperlab({"factorial", "--out", (dir / "nothing").string()});
    EXPECT_EQ(nothing.exitCode, 2) << nothing.err;
    EXPECT_NE(nothing.err.find("--recorded"), std::string::npos) << nothing.err;
    EXPECT_FALSE(fs::exists(dir / "nothing"));
}

}  // namespace
}  // namespace hopperlab::testing
