#include <gtest/gtest.h>

#include "ExperimentLoader.h"
#include "Random.h"

namespace hopperlab {
namespace {

std::string errorOf(const std::string& yaml) {
    try {
        parseExperiment(yaml, "bad.yaml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Sweep, RangeIncludesBothEndsWithRoundValues) {
    const Experiment e = parseExperiment(
        "scene: {obstacle: {height: 3}}\nsweep: {parameter: obstacle.diameter, from: 1.0, to: 3.0, step: 0.1}\n", "s.yaml");
    ASSERT_EQ(e.pointCount(), 21);
    EXPECT_EQ(*e.sweep[0].values[3], 1.3);
    EXPECT_EQ(*e.sweep[0].values[20], 3.0);
}

TEST(Sweep, TwoAxesNestOuterFirst) {
    const Experiment e = parseExperiment(R"(
scene: {obstacle: {diameter: 2}}
sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - {parameter: obstacle.diameter, values: [none, 1.5, 2.5]}
)",
                                         "s.yaml");
    ASSERT_EQ(e.pointCount(), 6);
    EXPECT_DOUBLE_EQ(e.sceneAt(0).hopper.angleDeg, 30);
    EXPECT_FALSE(e.sceneAt(0).hopper.obstacle);
    EXPECT_DOUBLE_EQ(e.sceneAt(2).hopper.obstacle->diameter, 2.5);
    EXPECT_DOUBLE_EQ(e.sceneAt(3).hopper.angleDeg, 40);
    EXPECT_FALSE(e.sceneAt(3).hopper.obstacle);
    EXPECT_DOUBLE_EQ(e.sceneAt(4).hopper.obstacle->diameter, 1.5);
    EXPECT_EQ(e.pointLabel(4), "hopper.angle = 40, obstacle.diameter = 1.5");
}

TEST(Sweep, SweepingAnObstacleFieldCreatesTheObstacle) {
    const Experiment e = parseExperiment("sweep: {parameter: obstacle.height, values: [2, 4]}\n", "s.yaml");
    ASSERT_TRUE(e.sceneAt(1).hopper.obstacle);
    EXPECT_DOUBLE_EQ(e.sceneAt(1).hopper.obstacle->height, 4);
    EXPECT_DOUBLE_EQ(e.sceneAt(1).hopper.obstacle->diameter, 2);
}

TEST(Sweep, BadAxesAreRejectedWithTheirPlace) {
    EXPECT_EQ(errorOf("sweep: {parameter: obstacle.diameter, from: 1, to: 3, step: 0}\n"),
              "bad.yaml:1:61: sweep.step: must not be zero");
    EXPECT_EQ(errorOf("sweep: {parameter: obstacle.diameter, from: 1, to: 3, step: -0.1}\n"),
              "bad.yaml:1:61: sweep.step: has the wrong sign to go from 1 to 3");
    EXPECT_NE(errorOf("sweep: {parameter: hopper.colour, values: [1]}\n")
                  .find("bad.yaml:1:20: sweep.parameter: unknown scene parameter 'hopper.colour'"),
              std::string::npos);
    EXPECT_EQ(errorOf("sweep: {parameter: hopper.angle, values: []}\n"),
              "bad.yaml:1:42: sweep.values: expected at least one value");
    EXPECT_NE(errorOf("sweep: {parameter: hopper.angle, values: [30, 95]}\n")
                  .find("sweep.values[1]: expected an angle"),
              std::string::npos);
    EXPECT_NE(errorOf("sweep: {parameter: particles.count, from: 1, to: 1e7, step: 1}\n").find("at most 100000"),
              std::string::npos);
    EXPECT_NE(errorOf("sweep: {parameter: hopper.angle, values: [none]}\n").find("expected a number"),
              std::string::npos);
}

TEST(Sweep, AnInvalidPointBlamesItsAxis) {
    const std::string e = errorOf("sweep:\n  - {parameter: obstacle.diameter, values: [2, 7]}\n");
    EXPECT_NE(e.find("bad.yaml:2:5: sweep[0] (obstacle.diameter = 7): the obstacle"), std::string::npos) << e;
}

TEST(Sweep, SeedsArePureFunctionsOfExperimentPointAndSample) {
    EXPECT_EQ(sampleSeed(1, 2, 3), sampleSeed(1, 2, 3));
    EXPECT_NE(sampleSeed(1, 2, 3), sampleSeed(1, 3, 2));
    EXPECT_NE(sampleSeed(1, 2, 3), sampleSeed(2, 2, 3));
    EXPECT_NE(sampleSeed(1, 0, 1), sampleSeed(1, 1, 0));
}

}  // namespace
}  // namespace hopperlab
