#include <gtest/gtest.h>

#include "experiment/ExperimentLoader.h"
#include "LoadError.h"
#include "sim/Random.h"

namespace hopperlab {
namespace {

using testing::loadErrorOf;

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
    EXPECT_EQ(loadErrorOf("sweep: {parameter: obstacle.diameter, from: 1, to: 3, step: 0}\n"),
              "bad.yaml:1:61: sweep.step: must not be zero");
    EXPECT_EQ(loadErrorOf("sweep: {parameter: obstacle.diameter, from: 1, to: 3, step: -0.1}\n"),
              "bad.yaml:1:61: sweep.step: has the wrong sign to go from 1 to 3");
    EXPECT_NE(loadErrorOf("sweep: {parameter: hopper.colour, values: [1]}\n")
                  .find("bad.yaml:1:20: sweep.parameter: unknown scene parameter 'hopper.colour'"),
              std::string::npos);
    EXPECT_EQ(loadErrorOf("sweep: {parameter: hopper.angle, values: []}\n"),
              "bad.yaml:1:42: sweep.values: expected at least one value");
    EXPECT_NE(loadErrorOf("sweep: {parameter: hopper.angle, values: [30, 95]}\n")
                  .find("sweep.values[1]: expected an angle"),
              std::string::npos);
    EXPECT_NE(loadErrorOf("sweep: {parameter: particles.count, from: 1, to: 1e7, step: 1}\n").find("at most 100000"),
              std::string::npos);
    EXPECT_NE(loadErrorOf("sweep: {parameter: hopper.angle, values: [none]}\n").find("expected a number"),
              std::string::npos);
}

TEST(Sweep, AnInvalidPointBlamesItsAxis) {
    const std::string e = loadErrorOf("sweep:\n  - {parameter: obstacle.diameter, values: [2, 7]}\n");
    EXPECT_NE(e.find("bad.yaml:2:5: sweep[0] (obstacle.diameter = 7): the obstacle"), std::string::npos) << e;
}

// theta x (D at the base H | H at the base D): 2 x (3 + 2) points.
const char* kUnionYaml = R"(
scene: {obstacle: {diameter: 2, height: 3}}
sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.5, 2.5]}
      - {parameter: obstacle.height, values: [2, 4]}
)";

TEST(Sweep, AUnionRunsEachMemberInTurnWithTheOthersAtTheBaseScene) {
    const Experiment e = parseExperiment(kUnionYaml, "u.yaml");
    ASSERT_EQ(e.pointCount(), 10);
    ASSERT_EQ(e.sweep.size(), 2u);
    EXPECT_TRUE(e.sweep[1].isUnion());
    EXPECT_EQ(e.sweep[1].size(), 5);
    EXPECT_EQ(e.sweptParameters(), (std::vector<std::string>{"hopper.angle", "obstacle.diameter", "obstacle.height"}));
    EXPECT_EQ(e.axisOf("obstacle.height"), 1);
    EXPECT_EQ(e.axisOf("hopper.angle"), 0);
    EXPECT_EQ(e.axisOf("particles.count"), -1);
    // Outer axis slowest; along the union, D's points, then H's.
    const std::vector<std::string> members = {"obstacle.diameter", "obstacle.diameter", "obstacle.diameter",
                                              "obstacle.height", "obstacle.height"};
    for (int k = 0; k < 10; ++k) {
        const std::vector<SweepSetting> s = e.pointSettings(k);
        ASSERT_EQ(s.size(), 2u);
        EXPECT_EQ(s[0].parameter, "hopper.angle");
        EXPECT_EQ(s[0].member, -1);
        EXPECT_EQ(*s[0].value, k < 5 ? 30.0 : 40.0);
        EXPECT_EQ(s[1].parameter, members[k % 5]) << k;
        EXPECT_EQ(s[1].member, k % 5 < 3 ? 0 : 1) << k;
    }
    EXPECT_FALSE(e.sceneAt(0).hopper.obstacle);
    // D's points keep the base H, H's points the base D.
    EXPECT_DOUBLE_EQ(e.sceneAt(1).hopper.obstacle->diameter, 1.5);
    EXPECT_DOUBLE_EQ(e.sceneAt(1).hopper.obstacle->height, 3.0);
    EXPECT_DOUBLE_EQ(e.sceneAt(8).hopper.obstacle->diameter, 2.0);
    EXPECT_DOUBLE_EQ(e.sceneAt(8).hopper.obstacle->height, 2.0);
    EXPECT_DOUBLE_EQ(e.sceneAt(9).hopper.obstacle->height, 4.0);
    EXPECT_DOUBLE_EQ(e.sceneAt(9).hopper.angleDeg, 40.0);
    EXPECT_EQ(e.pointLabel(0), "hopper.angle = 30, obstacle.diameter = none");
    EXPECT_EQ(e.pointLabel(9), "hopper.angle = 40, obstacle.height = 4");
    // What results.h5 stores under /sweep/: the member's own value, else the scene's.
    EXPECT_EQ(*e.parameterValue(9, "obstacle.height"), 4.0);
    EXPECT_EQ(*e.parameterValue(9, "obstacle.diameter"), 2.0);
    EXPECT_EQ(*e.parameterValue(2, "obstacle.height"), 3.0);
    EXPECT_FALSE(e.parameterValue(5, "obstacle.height"));  // no obstacle
    EXPECT_FALSE(e.parameterValue(5, "obstacle.diameter"));
    EXPECT_EQ(*e.parameterValue(5, "hopper.angle"), 40.0);
}

TEST(Sweep, AUnionAloneIsTheWholeSweep) {
    const Experiment e = parseExperiment(
        "sweep: {union: [{parameter: obstacle.diameter, values: [1.5, 2]}, {parameter: hopper.angle, from: 30, to: 40, step: 5}]}\n",
        "u.yaml");
    ASSERT_EQ(e.pointCount(), 5);
    EXPECT_DOUBLE_EQ(e.sceneAt(4).hopper.angleDeg, 40.0);
    EXPECT_DOUBLE_EQ(e.sceneAt(4).hopper.obstacle->diameter, 2.0);  // sweeping D made the default obstacle
    EXPECT_DOUBLE_EQ(e.sceneAt(0).hopper.angleDeg, 30.0);
}

TEST(Sweep, BadUnionsAreRejectedWithTheirPlace) {
    EXPECT_EQ(loadErrorOf("sweep:\n  - union: {parameter: obstacle.diameter, values: [1]}\n"),
              "bad.yaml:2:12: sweep[0].union: expected a list of axes {parameter, values | from, to, step}");
    EXPECT_EQ(loadErrorOf("sweep:\n  - union: []\n"), "bad.yaml:2:12: sweep[0].union: expected at least one axis");
    EXPECT_EQ(loadErrorOf("sweep:\n  - union: [{union: [{parameter: hopper.angle, values: [30]}]}]\n"),
              "bad.yaml:2:13: sweep[0].union[0]: a union cannot hold another union; list its axes in the outer one");
    EXPECT_EQ(loadErrorOf("sweep:\n  - {union: [{parameter: hopper.angle, values: [30]}], parameter: hopper.angle}\n"),
              "bad.yaml:2:56: sweep[0].parameter: a union holds only 'union: [axis, ...]'; give this key in one of its axes");
    EXPECT_EQ(loadErrorOf("sweep:\n  - {parameter: hopper.angle, values: [30]}\n  - union:\n"
                      "      - {parameter: obstacle.height, values: [2]}\n      - {parameter: hopper.angle, values: [40]}\n"),
              "bad.yaml:5:9: sweep[1].union[1].parameter: 'hopper.angle' is swept twice");
    EXPECT_EQ(loadErrorOf("sweep:\n  - union:\n      - {parameter: hopper.angle, values: [30, 95]}\n"),
              "bad.yaml:3:48: sweep[0].union[0].values[1]: expected an angle in degrees strictly between 0 and 90, got 95");
    EXPECT_EQ(loadErrorOf("sweep:\n  - union:\n      - {parameter: hopper.colour, values: [30]}\n")
                  .rfind("bad.yaml:3:21: sweep[0].union[0].parameter: unknown scene parameter 'hopper.colour'", 0),
              0u);
    EXPECT_EQ(loadErrorOf("sweep: {union: [{parameter: box.width, from: 13, to: 1e6, step: 10},"
                      " {parameter: box.height, from: 33, to: 1e6, step: 10}]}\n"),
              "bad.yaml:1:8: sweep: the union has 199996 points; at most 100000 are allowed");
}

TEST(Sweep, AnInvalidUnionPointBlamesItsMember) {
    const std::string e = loadErrorOf(R"(
scene: {obstacle: {diameter: 2, height: 3}}
sweep:
  - {parameter: hopper.angle, values: [30]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 2]}
      - {parameter: obstacle.height, values: [3, 15.5]}
)");
    EXPECT_EQ(e, "bad.yaml:7:9: sweep[1].union[1] (hopper.angle = 30, obstacle.height = 15.5): the obstacle (D = 2 m, "
                 "H = 15.5 m) reaches 16.5 m above the neck, past the top of the box (box.height / 2 = 16 m)");
}

TEST(Sweep, SeedsArePureFunctionsOfExperimentPointAndSample) {
    EXPECT_EQ(sampleSeed(1, 2, 3), sampleSeed(1, 2, 3));
    EXPECT_NE(sampleSeed(1, 2, 3), sampleSeed(1, 3, 2));
    EXPECT_NE(sampleSeed(1, 2, 3), sampleSeed(2, 2, 3));
    EXPECT_NE(sampleSeed(1, 0, 1), sampleSeed(1, 1, 0));
}

}  // namespace
}  // namespace hopperlab
