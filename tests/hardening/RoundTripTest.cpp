// Numbers survive their round trips (README.md, "Hostile input"): what
// hopperlab writes to be read back (a confirmation file, factorial.csv) it
// writes exactly, so the confirmation `factorial` writes for a scan whose
// best D has 17 significant digits is accepted by `factorial --confirmed`
// once it has run; and a table whose number does not read exactly (trailing
// characters, beyond a double's range) is refused naming the file, line,
// column and text, never read in part or as an infinity.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// One factorial cell whose every obstacle value needs 17 significant
// digits (the next double above 1.835, 2, 2.5 and 3): written with six,
// as the confirmation file used to, none is the scan's point.
const char* kScan = R"(
name: round_trip
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.8350000000000002, 2.0000000000000004]}
      - {parameter: obstacle.height, values: [2.5000000000000004, 3.0000000000000004]}
)";

class RoundTrip : public ::testing::Test {
protected:
    ScratchFolder dir{"round-trip"};
};

TEST_F(RoundTrip, TheConfirmationFactorialWritesIsAcceptedOnceItHasRun) {
    const std::string yaml = (dir / "scan.yaml").string();
    std::ofstream(yaml) << kScan;
    ASSERT_EQ(runHopperlab({"run", yaml, "--out", (dir / "scan").string(), "--quiet"}).exitCode, 0);
    const std::string scan = (dir / "scan" / "results.h5").string();
    const fs::path summary = dir / "factorial";
    const Outcome first = runHopperlab({"factorial", scan, "--out", summary.string()});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    std::string confirmation;
    for (const auto& f : fs::directory_iterator(summary / "confirm")) confirmation = f.path().string();
    ASSERT_FALSE(confirmation.empty());
    const std::string text = readFile(confirmation);
    EXPECT_TRUE(text.find("1.8350000000000002") != std::string::npos ||
                text.find("2.0000000000000004") != std::string::npos)
        << text;

    ASSERT_EQ(runHopperlab({"run", confirmation, "--out", (dir / "confirm").string(), "--quiet"}).exitCode, 0);
    const Outcome confirmed = runHopperlab({"factorial", scan, "--confirmed", (dir / "confirm" / "results.h5").string(),
                                            "--out", summary.string()});
    EXPECT_EQ(confirmed.exitCode, 0) << confirmed.err;
    EXPECT_EQ(confirmed.out.find("to confirm"), std::string::npos) << confirmed.out;

    // factorial.csv holds the best points exactly, and reads back as the scan's.
    const std::string csv = readFile((summary / "factorial.csv").string());
    EXPECT_NE(csv.find("00000000000004,"), std::string::npos) << csv;
    const Outcome recorded =
        runHopperlab({"factorial", "--recorded", (summary / "factorial.csv").string(), "--out",
                      (dir / "again").string()});
    EXPECT_EQ(recorded.exitCode, 0) << recorded.err;
    EXPECT_EQ(readFile((dir / "again" / "factorial.csv").string()), csv);
}

TEST_F(RoundTrip, ANumberOfATableThatDoesNotReadExactlyIsRefusedNamingItsPlace) {
    const std::string header =
        "hopper.wall_thickness,contact.wall_friction,refill,contact.friction,contact.damping_mass,q_open,"
        "q_open_stderr,best_d,q_best_d_scan,q_best_d_scan_stderr,best_h,q_best_h_scan,q_best_h_scan_stderr,"
        "confirmed,q_open_fresh,q_open_fresh_stderr,q_best_d_fresh,q_best_d_fresh_stderr,q_best_h_fresh,"
        "q_best_h_fresh_stderr,gain_d,gain_d_stderr,gain_h,gain_h_stderr,source\n";
    const auto row = [](const std::string& bestD) {
        return "0,same,keep,0.3,effective,40,1," + bestD + ",41,1,3,42,1,1,40,1,41,1,42,1,1,1.4,2,1.4,scan.h5\n";
    };
    const std::string table = (dir / "factorial.csv").string();
    for (const auto& [bestD, why] : std::vector<std::pair<std::string, std::string>>{
             {"1e999", "is out of the range of a double"},
             {"1.835abc", "is not a number"},
             {" 1.835", "is not a number"},
             {"0x1.d5p0", "is not a number"},
             {"inf", "is not finite"}}) {
        std::ofstream(table) << header << row(bestD);
        const Outcome o = runHopperlab({"factorial", "--recorded", table, "--out", (dir / "out").string()});
        EXPECT_EQ(o.exitCode, 2) << bestD;
        EXPECT_EQ(o.err, "error: " + table + ": line 2: best_d: '" + bestD + "' " + why + "\n") << bestD;
    }
    std::ofstream(table) << header << row("1.8350000000000002");
    EXPECT_EQ(runHopperlab({"factorial", "--recorded", table, "--out", (dir / "out").string()}).exitCode, 0);
    EXPECT_NE(readFile((dir / "out" / "factorial.csv").string()).find(",1.8350000000000002,"), std::string::npos);
}

}  // namespace
}  // namespace hopperlab::testing
