// Errors blame the right place: a field that is valid in the base scene but
// not at some sweep point (because another axis moves) is named with that
// point's index and values, so the message says which value to change;
// a swept field itself still blames its axis.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

class SweepPointErrors : public ::testing::Test {
protected:
    // The one-line error `check` and `run` both give (exit 2, nothing written).
    std::string refusal(const std::string& yaml) {
        const std::string file = (dir / "experiment.yaml").string();
        std::ofstream(file) << yaml;
        const Outcome checked = runHopperlab({"check", file});
        EXPECT_EQ(checked.exitCode, 2) << checked.out << checked.err;
        const Outcome ran = runHopperlab({"run", file, "--out", (dir / "out").string(), "--quiet"});
        EXPECT_EQ(ran.exitCode, 2) << ran.err;
        EXPECT_EQ(ran.err, checked.err);
        EXPECT_FALSE(fs::exists(dir / "out"));
        EXPECT_EQ(std::count(checked.err.begin(), checked.err.end(), '\n'), 1) << checked.err;
        return checked.err;
    }
    ScratchFolder dir{"sweep-point"};
};

TEST_F(SweepPointErrors, ACountThatFitsOnlySomeSweptDiametersNamesThePointAndTheCount) {
    // 120 discs fit at d = 0.3 m (point 0), not at d = 1.5 m (point 1).
    const std::string err = refusal(R"(scene:
  particles: {count: 120}
sweep: {parameter: particles.diameter, values: [0.3, 1.5]}
)");
    EXPECT_EQ(err, "error: " + (dir / "experiment.yaml").string() +
                       ":2:22: sweep point 1 (particles.diameter = 1.5): scene.particles.count: 120 discs of diameter "
                       "1.5 m cannot be placed in this hopper; at most 96 can\n");
}

TEST_F(SweepPointErrors, AnObstacleOutgrownByASweptBoxHeightNamesThePoint) {
    const std::string err = refusal(R"(scene:
  obstacle: {diameter: 1, height: 3}
sweep: {parameter: box.height, values: [32, 4]}
)");
    EXPECT_EQ(err, "error: " + (dir / "experiment.yaml").string() +
                       ":2:35: sweep point 1 (box.height = 4): scene.obstacle.height: the obstacle (D = 1 m, H = 3 m) "
                       "reaches 3.5 m above the neck, past the top of the box (box.height / 2 = 2 m)\n");
}

TEST_F(SweepPointErrors, ATimeStepUnstableAtASweptStiffnessNamesThePointOfEveryAxis) {
    // dt = 1e-4 s is stable at kn = 1e8 (t_c / 5 = 1.25e-4 s), not at 1e10.
    const std::string err = refusal(R"(run: {dt: 0.0001, duration: 2, warmup: 1}
sweep:
  - {parameter: hopper.angle, values: [20, 30]}
  - {parameter: contact.kn, values: [1.0e8, 1.0e10]}
)");
    EXPECT_NE(err.find(":1:11: sweep point 1 (hopper.angle = 20, contact.kn = 1e+10): run.dt: dt = 0.0001 s is above "
                       "the stability limit t_c / 5 = "),
              std::string::npos)
        << err;
}

TEST_F(SweepPointErrors, ASweptFieldItselfStillBlamesItsAxis) {
    const std::string err = refusal(R"(sweep: {parameter: particles.count, values: [120, 100000]}
)");
    EXPECT_NE(err.find(":1:8: sweep[0] (particles.count = 100000): 100000 discs of diameter 0.317 m cannot be placed "
                       "in this hopper; at most "),
              std::string::npos)
        << err;
}

}  // namespace
}  // namespace hopperlab::testing
