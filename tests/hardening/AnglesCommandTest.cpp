// `hopperlab angles PART.yaml...`: the parts' records (points.csv from
// `export --per-point`, factorial.csv of a one-cell `factorial` with its
// confirmation) give the table and figures against the angle. A record
// that is missing, another experiment's or unconfirmed, and a bad
// reference file, stop the command with exit 2 and one line naming the
// file, and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "TinyScan.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// One part at one angle.
std::string partYaml(int theta) {
    return tinyScanYaml("part_theta" + std::to_string(theta), "hopper: {angle: " + std::to_string(theta) + "}");
}


class AnglesCommand : public ::testing::Test {
protected:
    ScratchFolder dir{"angles-cli"};
    void SetUp() override {
        fs::create_directories(dir / "record");
    }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream((dir / name).string()) << text;
        return (dir / name).string();
    }
    // The steps of experiments/study/best_reading/run.sh for one part: scan,
    // factorial, confirmation, factorial again, the record.
    std::string measure(int theta) {
        const std::string name = "part_theta" + std::to_string(theta);
        const std::string yaml = write(name + ".yaml", partYaml(theta));
        const fs::path run = dir / "runs" / name;
        EXPECT_EQ(runHopperlab({"run", yaml, "--out", run.string(), "--quiet"}).exitCode, 0);
        const std::string scan = (run / "results.h5").string();
        EXPECT_EQ(runHopperlab({"factorial", scan, "--out", (run / "factorial").string()}).exitCode, 0);
        std::string confirmation;
        for (const auto& f : fs::directory_iterator(run / "factorial" / "confirm")) confirmation = f.path().string();
        EXPECT_EQ(runHopperlab({"run", confirmation, "--out", (run / "confirm").string(), "--quiet"}).exitCode, 0);
        EXPECT_EQ(runHopperlab({"factorial", scan, "--confirmed", (run / "confirm" / "results.h5").string(), "--out",
                                (run / "factorial").string()})
                      .exitCode,
                  0);
        const fs::path record = dir / "record" / name;
        fs::create_directories(record);
        EXPECT_EQ(runHopperlab({"export", scan, "--per-point", "--out", (record / "points.csv").string()}).exitCode, 0);
        fs::copy_file(run / "factorial" / "factorial.csv", record / "factorial.csv");
        return yaml;
    }
};

TEST_F(AnglesCommand, TwoRecordedPartsGiveTheTableAndTheFigures) {
    const std::string a = measure(30), b = measure(40);
    const std::string refs = write("refs.yaml", "optimum: [{label: published, flowrate: 50, error: 1, x: 30}]\n");
    const fs::path out = dir / "angles";
    const Outcome o = runHopperlab({"angles", b, a, "--references", refs, "--out", out.string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    const std::string md = readFile((out / "angles.md").string());
    // Sorted by angle, each with its gains from the fresh seeds.
    const std::size_t at30 = md.find("\n| 30 | "), at40 = md.find("\n| 40 | ");
    EXPECT_NE(at30, std::string::npos) << md;
    EXPECT_NE(at40, std::string::npos) << md;
    EXPECT_LT(at30, at40);
    const std::string csv = readFile((out / "angles.csv").string());
    EXPECT_NE(csv.find(",part_theta30\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",part_theta40\n"), std::string::npos) << csv;
    for (const char* png : {"optimum_vs_angle.png", "gain_vs_angle.png"})
        EXPECT_TRUE(fs::exists(out / png)) << png;
}

TEST_F(AnglesCommand, ABadRecordOrReferenceFileStopsItAndWritesNothing) {
    const std::string a = measure(30);
    const std::string other = write("part_theta35.yaml", partYaml(35));
    const fs::path out = dir / "angles";
    auto refused = [&](const std::vector<std::string>& args, const std::string& message) {
        const Outcome o = runHopperlab(args);
        EXPECT_EQ(o.exitCode, 2) << o.err;
        EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
        EXPECT_FALSE(fs::exists(out / "angles.md"));
    };
    // No record for the part.
    refused({"angles", a, other, "--out", out.string()},
            (dir / "record" / "part_theta35" / "points.csv").string() + ": cannot be read");
    // A record that is not the part's: a points table of another sweep.
    fs::create_directories(dir / "record" / "part_theta35");
    const std::string shorter = write("record/part_theta35/points.csv",
                                      "point,label,aperture_over_d,valid_samples,flowrate_mean,flowrate_stderr\n"
                                      "0,obstacle.diameter = none,6.3,2,10,1\n");
    fs::copy_file(dir / "record" / "part_theta30" / "factorial.csv", dir / "record" / "part_theta35" / "factorial.csv");
    refused({"angles", other, "--out", out.string()}, shorter + ": 1 point(s), but part_theta35 has 5: not its record");
    // A reference file with a typo.
    const std::string refs = write("refs.yaml", "optimun: []\n");
    refused({"angles", a, "--references", refs, "--out", out.string()},
            refs + ":1:1: optimun: unknown key; expected one of optimum, gain, aperture");
    // Twice the same part.
    refused({"angles", a, a, "--out", out.string()}, "both hold");
}

}  // namespace
}  // namespace hopperlab::testing
