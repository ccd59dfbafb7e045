#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "experiment/ExperimentLoader.h"
#include "LoadError.h"
#include "sim/Hopper.h"

// The scene options of the fidelity study in YAML: wall thickness, wall
// friction, damping mass and refill, each readable, sweepable and written
// back by the resolved experiment.
namespace hopperlab {
namespace {

using testing::loadErrorOf;

TEST(SceneOptions, DefaultsAreTodaysScene) {
    const Experiment e = parseExperiment("name: x\n", "x.yaml");
    EXPECT_EQ(e.scene.hopper.wallThickness, 0.0);
    EXPECT_FALSE(e.scene.contact.wallFriction.has_value());
    EXPECT_EQ(e.scene.contact.wallFrictionValue(), e.scene.contact.friction);
    EXPECT_EQ(e.scene.contact.dampingMass, DampingMass::Effective);
    EXPECT_EQ(e.scene.refill, RefillMode::Keep);
}

TEST(SceneOptions, ReadsEachOption) {
    const Experiment e = parseExperiment(R"(
name: x
scene:
  hopper: {wall_thickness: 0.1585}
  contact: {friction: 0.3, wall_friction: 0.5, damping_mass: particle}
  refill: rest
)",
                                         "x.yaml");
    EXPECT_DOUBLE_EQ(e.scene.hopper.wallThickness, 0.1585);
    EXPECT_DOUBLE_EQ(e.scene.contact.wallFrictionValue(), 0.5);
    EXPECT_DOUBLE_EQ(e.scene.contact.friction, 0.3);
    EXPECT_EQ(e.scene.contact.dampingMass, DampingMass::Particle);
    EXPECT_EQ(e.scene.refill, RefillMode::Rest);
}

// `same` keeps the wall friction on the particle friction, also when a
// sweep moves the latter, and the resolved experiment says so, so `plot`
// (which re-reads it) sees the same scenes.
TEST(SceneOptions, WallFrictionSameFollowsASweptFriction) {
    const Experiment e = parseExperiment(R"(
name: x
scene:
  contact: {wall_friction: same}
sweep:
  - {parameter: contact.friction, values: [0.1, 0.3]}
)",
                                         "x.yaml");
    EXPECT_DOUBLE_EQ(e.sceneAt(1).contact.wallFrictionValue(), 0.3);
    const std::string resolved = resolvedYaml(e);
    EXPECT_NE(resolved.find("wall_friction: same"), std::string::npos) << resolved;
    const Experiment again = parseExperiment(resolved, "again.yaml");
    EXPECT_DOUBLE_EQ(again.sceneAt(1).contact.wallFrictionValue(), 0.3);
}

TEST(SceneOptions, ChoicesAreSweepableAndNamedInLabels) {
    const Experiment e = parseExperiment(R"(
name: x
sweep:
  - {parameter: refill, values: [keep, rest]}
  - {parameter: contact.damping_mass, values: [effective, particle]}
  - {parameter: hopper.wall_thickness, values: [0, 0.1585]}
)",
                                         "x.yaml");
    ASSERT_EQ(e.pointCount(), 8);
    EXPECT_EQ(e.sceneAt(0).refill, RefillMode::Keep);
    EXPECT_EQ(e.sceneAt(7).refill, RefillMode::Rest);
    EXPECT_EQ(e.sceneAt(7).contact.dampingMass, DampingMass::Particle);
    EXPECT_DOUBLE_EQ(e.sceneAt(7).hopper.wallThickness, 0.1585);
    const std::string label = e.pointLabel(7);
    EXPECT_NE(label.find("rest"), std::string::npos) << label;
    EXPECT_NE(label.find("particle"), std::string::npos) << label;
    const std::string resolved = resolvedYaml(e);
    EXPECT_NE(resolved.find("values: [keep, rest]"), std::string::npos) << resolved;
    EXPECT_EQ(parseExperiment(resolved, "again.yaml").pointCount(), 8);
}

TEST(SceneOptions, BadValuesNameTheField) {
    EXPECT_EQ(loadErrorOf("name: x\nscene:\n  contact: {damping_mass: heavy}\n"),
              "bad.yaml:3:27: scene.contact.damping_mass: expected 'effective' or 'particle', got 'heavy'");
    EXPECT_EQ(loadErrorOf("name: x\nscene:\n  refill: sometimes\n"),
              "bad.yaml:3:11: scene.refill: expected 'keep' or 'rest', got 'sometimes'");
    EXPECT_EQ(loadErrorOf("name: x\nscene:\n  hopper: {wall_thickness: -0.1}\n"),
              "bad.yaml:3:28: scene.hopper.wall_thickness: expected a number >= 0, got -0.1");
    EXPECT_NE(loadErrorOf("name: x\nsweep:\n  - {parameter: refill, from: 0, to: 1, step: 1}\n")
                  .find("sweep[0]: 'refill' is a choice: give 'values: [...]' with its words"),
              std::string::npos);
    EXPECT_NE(loadErrorOf("name: x\nsweep:\n  - {parameter: contact.wall_friction, values: [same, 0.5]}\n")
                  .find("a sweep takes values, not 'same'"),
              std::string::npos);
}

// Walls so thick that the clear neck or aperture is narrower than a disc
// are refused before anything runs, naming the thickness.
TEST(SceneOptions, ThicknessThatClosesAGapIsRefused) {
    const std::string neck = loadErrorOf("name: x\nscene:\n  hopper: {wall_thickness: 0.85}\n");
    EXPECT_NE(neck.find("scene.hopper.wall_thickness: walls of thickness r_w = 0.85 m leave a clear neck of 0.3 m, "
                        "narrower than a disc (0.317 m)"),
              std::string::npos)
        << neck;
    const std::string aperture = loadErrorOf(
        "name: x\nscene:\n  obstacle: {diameter: 2, height: 3}\nsweep:\n"
        "  - {parameter: hopper.wall_thickness, values: [0.1, 1.2]}\n");
    EXPECT_NE(aperture.find("sweep[0] (hopper.wall_thickness = 1.2): walls of thickness r_w = 1.2 m leave a clear aperture"),
              std::string::npos)
        << aperture;
    EXPECT_EQ(loadErrorOf("name: x\nscene:\n  hopper: {wall_thickness: 0.1585}\n  obstacle: {diameter: 2, height: 3}\n"), "");
}

}  // namespace
}  // namespace hopperlab
