#include <gtest/gtest.h>

#include <string>

#include "experiment/ExperimentLoader.h"
#include "LoadError.h"

namespace hopperlab {
namespace {

using testing::loadErrorOf;

TEST(Loader, MinimalFileGivesTheDefaultsWithoutObstacle) {
    const Experiment e = parseExperiment("name: x\n", "x.yaml");
    EXPECT_EQ(e.name, "x");
    EXPECT_FALSE(e.scene.hopper.obstacle.has_value());
    EXPECT_EQ(e.scene.particles.count, 414);
    EXPECT_DOUBLE_EQ(e.scene.hopper.angleDeg, 30.0);
    EXPECT_EQ(e.run.samples, 32);
    EXPECT_DOUBLE_EQ(e.run.duration, 60.0);
    EXPECT_TRUE(e.dtAuto);
    EXPECT_EQ(e.pointCount(), 1);
}

TEST(Loader, ReadsEverySection) {
    const Experiment e = parseExperiment(R"(
name: full
scene:
  box: {width: 14, height: 30}
  hopper: {neck_width: 2.5, angle: 40}
  obstacle: {diameter: 1.5, height: 2.5}
  particles: {count: 300, diameter: 0.3, mass: 7, polydispersity: 0.1}
  contact: {kn: 2e8, kt_over_kn: 0.2, friction: 0.5, gamma_n: 500, gamma_t: 50}
  gravity: 9.81
  refill: rest
run: {duration: 20, warmup: 2, dt: 1e-5, samples: 4, seed: 7, band: {half_height: 0.1, snapshots: 10}}
)",
                                         "full.yaml");
    EXPECT_DOUBLE_EQ(e.scene.hopper.boxWidth, 14);
    EXPECT_DOUBLE_EQ(e.scene.hopper.angleDeg, 40);
    ASSERT_TRUE(e.scene.hopper.obstacle);
    EXPECT_DOUBLE_EQ(e.scene.hopper.obstacle->diameter, 1.5);
    EXPECT_EQ(e.scene.particles.count, 300);
    EXPECT_DOUBLE_EQ(e.scene.particles.polydispersity, 0.1);
    EXPECT_DOUBLE_EQ(e.scene.contact.kn, 2e8);
    EXPECT_DOUBLE_EQ(e.scene.contact.friction, 0.5);
    EXPECT_DOUBLE_EQ(e.scene.gravity, 9.81);
    EXPECT_EQ(e.scene.refill, RefillMode::Rest);
    EXPECT_FALSE(e.dtAuto);
    EXPECT_DOUBLE_EQ(e.run.dt, 1e-5);
    EXPECT_EQ(e.run.seed, 7u);
    EXPECT_EQ(e.run.band.snapshots, 10);
}

TEST(Loader, UnknownKeyNamesFileLineColumnAndPath) {
    EXPECT_EQ(loadErrorOf("scene:\n  hopper:\n    angel: 30\n"),
              "bad.yaml:3:5: scene.hopper.angel: unknown key; expected one of neck_width, angle, wall_thickness");
}

TEST(Loader, WrongTypeIsRejected) {
    EXPECT_EQ(loadErrorOf("scene:\n  hopper: {angle: steep}\n"),
              "bad.yaml:2:19: scene.hopper.angle: expected a number, got 'steep'");
    EXPECT_EQ(loadErrorOf("run:\n  samples: 2.5\n"),
              "bad.yaml:2:12: run.samples: expected a whole number from 1 to 100000, got 2.5");
}

TEST(Loader, NonPositivePhysicalQuantitiesAreRejected) {
    EXPECT_EQ(loadErrorOf("scene:\n  particles: {diameter: -0.3}\n"),
              "bad.yaml:2:25: scene.particles.diameter: expected a positive number, got -0.3");
    EXPECT_EQ(loadErrorOf("scene:\n  contact: {kn: 0}\n"),
              "bad.yaml:2:17: scene.contact.kn: expected a positive number, got 0");
    EXPECT_EQ(loadErrorOf("run: {duration: 0}\n"), "bad.yaml:1:17: run.duration: expected a positive number, got 0");
}

TEST(Loader, NanAndInfinityAreRejected) {
    EXPECT_NE(loadErrorOf("scene:\n  gravity: .nan\n").find("scene.gravity: expected a finite number"), std::string::npos);
    EXPECT_NE(loadErrorOf("scene:\n  contact: {kn: .inf}\n").find("scene.contact.kn: expected a finite number"),
              std::string::npos);
}

TEST(Loader, AngleOutsideZeroToNinetyIsRejected) {
    EXPECT_EQ(loadErrorOf("scene:\n  hopper: {angle: 90}\n"),
              "bad.yaml:2:19: scene.hopper.angle: expected an angle in degrees strictly between 0 and 90, got 90");
    EXPECT_NE(loadErrorOf("scene:\n  hopper: {angle: 0}\n"), "");
}

TEST(Loader, ObstacleOverlappingAWallIsRejected) {
    const std::string e = loadErrorOf("scene:\n  obstacle: {diameter: 6, height: 3}\n");
    EXPECT_NE(e.find("bad.yaml:2:24: scene.obstacle.diameter: the obstacle (D = 6 m, H = 3 m) overlaps a hopper wall"),
              std::string::npos)
        << e;
}

TEST(Loader, TooManyParticlesSaysHowManyFit) {
    const std::string e = loadErrorOf("scene:\n  particles: {count: 50000}\n");
    EXPECT_NE(e.find("bad.yaml:2:22: scene.particles.count: 50000 discs of diameter 0.317 m cannot be placed in this hopper; at most "),
              std::string::npos)
        << e;
}

TEST(Loader, DiscWiderThanTheNeckIsRejected) {
    EXPECT_NE(loadErrorOf("scene:\n  particles: {diameter: 2.5, mass: 100}\n").find("cannot pass a neck"), std::string::npos);
}

TEST(Loader, ExplicitDtAboveTheStabilityLimitIsRefusedWithTheLimit) {
    const std::string e = loadErrorOf("run: {dt: 1e-3}\n");
    EXPECT_NE(e.find("bad.yaml:1:11: run.dt: dt = 0.001 s is above the stability limit t_c / 5 = 0.000125"),
              std::string::npos)
        << e;
}

TEST(Loader, DuplicateKeysAreRejected) {
    EXPECT_EQ(loadErrorOf("run:\n  samples: 2\n  samples: 3\n"), "bad.yaml:3:3: run.samples: duplicate key");
}

TEST(Loader, SyntaxErrorsGiveTheirPlace) {
    const std::string e = loadErrorOf("scene:\n  hopper: {angle: 30]\n");
    EXPECT_EQ(e.rfind("bad.yaml:", 0), 0u) << e;
    EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

// Refused before yaml-cpp, which can loop for minutes on an open flow.
TEST(Loader, AFlowNeverClosedIsNamedWhereItOpens) {
    EXPECT_EQ(loadErrorOf("scene:\n  hopper: {angle: [30\n"),
              "bad.yaml:2:11: '{' is never closed (no matching '}' before the end of the file)");
}

TEST(Loader, WarmupMustBeShorterThanDuration) {
    EXPECT_NE(loadErrorOf("run: {duration: 5, warmup: 5}\n").find("run.warmup: must be shorter than run.duration"),
              std::string::npos);
}

TEST(Loader, MissingFileAndDirectoryAreNamed) {
    try {
        loadExperiment("/nonexistent/x.yaml");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/x.yaml: cannot open the experiment file: No such file or directory");
    }
    try {
        loadExperiment("/tmp");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "/tmp: is a directory, not an experiment file");
    }
}

TEST(Loader, OverridesAreValidated) {
    Experiment e = parseExperiment("run: {duration: 10, warmup: 2}\n", "x.yaml");
    applyOverrides(e, {3, 4.0});
    EXPECT_EQ(e.run.samples, 3);
    EXPECT_DOUBLE_EQ(e.run.duration, 4.0);
    EXPECT_THROW(applyOverrides(e, {std::nullopt, 1.0}), InputError);
}

TEST(Loader, ResolvedYamlLoadsBackToTheSameExperiment) {
    const Experiment a = parseExperiment(
        "scene: {obstacle: {diameter: 1.5}, particles: {count: 200}}\nsweep: {parameter: hopper.angle, values: [30, 40]}\n",
        "a.yaml");
    const Experiment b = parseExperiment(resolvedYaml(a), "b.yaml");
    EXPECT_EQ(resolvedYaml(a), resolvedYaml(b));
    EXPECT_EQ(b.pointCount(), 2);
    EXPECT_DOUBLE_EQ(b.scene.hopper.obstacle->diameter, 1.5);
}

// Numbers are written as the shortest decimal that reads back as the same
// double: a grid built by adding 0.1 reads 1.6, not 1.6000000000000001,
// and a value no short decimal gives keeps every digit it needs.
TEST(Loader, ResolvedYamlWritesTheShortestExactNumbers) {
    const Experiment a = parseExperiment(
        "scene: {obstacle: {diameter: 2, height: 3}, hopper: {angle: 30.000000000000004}}\n"
        "run: {band: {half_height: 0.05}}\n"
        "sweep: {parameter: obstacle.diameter, values: [none, 1.6, 2.3, 0.30000000000000004]}\n",
        "a.yaml");
    const std::string yaml = resolvedYaml(a);
    EXPECT_NE(yaml.find("values: [none, 1.6, 2.3, 0.30000000000000004]"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("angle: 30.000000000000004\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("half_height: 0.05\n"), std::string::npos) << yaml;
    // An exponent keeps a decimal point, as YAML 1.1 readers need.
    EXPECT_NE(yaml.find("kn: 1.0e+08\n"), std::string::npos) << yaml;
    const Experiment b = parseExperiment(yaml, "b.yaml");
    EXPECT_EQ(b.scene.hopper.angleDeg, a.scene.hopper.angleDeg);
    EXPECT_EQ(b.run.band.halfHeight, 0.05);
    EXPECT_EQ(b.scene.contact.kn, a.scene.contact.kn);
    ASSERT_EQ(b.pointCount(), 4);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(b.pointLabel(k), a.pointLabel(k));
    EXPECT_EQ(resolvedYaml(b), yaml);
}

TEST(Loader, ResolvedYamlKeepsAUnion) {
    const Experiment a = parseExperiment(R"(
scene: {obstacle: {diameter: 2, height: 3}}
sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.5]}
      - {parameter: obstacle.height, from: 2, to: 4, step: 1}
outputs:
  plots: [{type: optimum_vs_parameter, x: hopper.angle}]
)",
                                         "a.yaml");
    const std::string yaml = resolvedYaml(a);
    EXPECT_NE(yaml.find("  - union:\n      - parameter: obstacle.diameter\n        values: [none, 1.5]\n"
                        "      - parameter: obstacle.height\n        values: [2, 3, 4]\n"),
              std::string::npos)
        << yaml;
    EXPECT_NE(yaml.find("type: optimum_vs_parameter"), std::string::npos) << yaml;
    const Experiment b = parseExperiment(yaml, "b.yaml");
    EXPECT_EQ(resolvedYaml(b), yaml);
    ASSERT_EQ(b.pointCount(), 10);
    for (int k = 0; k < 10; ++k) EXPECT_EQ(b.pointLabel(k), a.pointLabel(k));
}

TEST(Loader, APlotTakesReferenceFlowratesAndTheResolvedYamlKeepsThem) {
    const Experiment a = parseExperiment(R"(
sweep: [{parameter: obstacle.diameter, values: [none, 1.5, 2]}]
outputs:
  plots:
    - type: flowrate_vs_parameter
      x: obstacle.diameter
      references:
        - {label: "published, no obstacle", flowrate: 74.2, error: 0.1}
        - {label: published best, flowrate: 77.8, error: 0.3, x: 1.9}
)",
                                         "a.yaml");
    const std::vector<ReferenceFlowrate>& refs = a.outputs.plots.at(0).references;
    ASSERT_EQ(refs.size(), 2u);
    EXPECT_EQ(refs[0].label, "published, no obstacle");
    EXPECT_DOUBLE_EQ(refs[0].flowrate, 74.2);
    EXPECT_DOUBLE_EQ(refs[0].error, 0.1);
    EXPECT_FALSE(refs[0].x);
    ASSERT_TRUE(refs[1].x);
    EXPECT_DOUBLE_EQ(*refs[1].x, 1.9);
    const std::string yaml = resolvedYaml(a);
    EXPECT_NE(yaml.find("{label: published best, flowrate: 77.8, error: 0.3, x: 1.9}"), std::string::npos) << yaml;
    const Experiment b = parseExperiment(yaml, "b.yaml");
    EXPECT_EQ(resolvedYaml(b), yaml);
    ASSERT_EQ(b.outputs.plots.at(0).references.size(), 2u);
    EXPECT_DOUBLE_EQ(b.outputs.plots[0].references[1].flowrate, 77.8);
}

TEST(Loader, AReferenceFlowrateNeedsALabelAndAValueAndAFlowratePlot) {
    const std::string sweep = "sweep: [{parameter: obstacle.diameter, values: [none, 1.5, 2]}]\n";
    EXPECT_EQ(loadErrorOf(sweep + "outputs: {plots: [{type: flowrate_vs_parameter, x: obstacle.diameter, "
                              "references: [{label: published}]}]}\n"),
              "bad.yaml:2:84: outputs.plots[0].references[0]: missing 'flowrate': the value in 1/s");
    EXPECT_EQ(loadErrorOf(sweep + "outputs: {plots: [{type: flowrate_vs_parameter, x: obstacle.diameter, "
                              "references: [{flowrate: 70}]}]}\n"),
              "bad.yaml:2:84: outputs.plots[0].references[0]: missing 'label': the legend's words for this value");
    EXPECT_EQ(loadErrorOf(sweep + "outputs: {plots: [{type: flowrate_vs_parameter, x: obstacle.diameter, "
                              "references: [{label: a, flowrate: 70, error: -1}]}]}\n"),
              "bad.yaml:2:116: outputs.plots[0].references[0].error: expected a number >= 0, got -1");
    EXPECT_EQ(loadErrorOf(sweep + "outputs: {plots: [{type: flowrate_vs_parameter, x: obstacle.diameter, "
                              "references: []}]}\n"),
              "bad.yaml:2:83: outputs.plots[0].references: expected a non-empty list of {label, flowrate, error, x} "
              "entries");
    EXPECT_EQ(loadErrorOf(sweep + "outputs: {plots: [{type: band_vs_parameter, x: obstacle.diameter, "
                              "references: [{label: a, flowrate: 70}]}]}\n"),
              "bad.yaml:2:79: outputs.plots[0].references: reference flowrates are drawn on flowrate_vs_parameter, "
              "flowrate_vs_aperture and optimum_vs_parameter plots only");
}

TEST(Loader, TheOptimumPlotNeedsAWholeAxisAndSomethingToOptimise) {
    const std::string angles = "sweep: [{parameter: hopper.angle, values: [30, 40]}, ";
    EXPECT_EQ(loadErrorOf(angles + "{parameter: particles.count, values: [100, 200]}]\n"
                               "outputs: {plots: [{type: optimum_vs_parameter, x: hopper.angle}]}\n"),
              "bad.yaml:2:19: outputs.plots[0].type: optimum_vs_parameter needs an obstacle.diameter or "
              "obstacle.height axis (or union member) besides x to take the best flowrate over");
    EXPECT_EQ(loadErrorOf(angles + "{union: [{parameter: obstacle.diameter, values: [1.5, 2]}, "
                               "{parameter: obstacle.height, values: [2, 3]}]}]\n"
                               "outputs: {plots: [{type: optimum_vs_parameter, x: obstacle.height}]}\n"),
              "bad.yaml:2:19: outputs.plots[0].x: 'obstacle.height' is swept by a union member; plot the optimum "
              "against a whole axis such as hopper.angle");
    EXPECT_EQ(loadErrorOf(angles + "{parameter: obstacle.diameter, values: [1.5, 2]}]\n"
                               "outputs: {plots: [{type: optimum_vs_parameter}]}\n"),
              "bad.yaml:2:19: outputs.plots[0].x: missing: the swept parameter to plot against");
    // Optimising D against H (both plain axes) is allowed.
    EXPECT_EQ(loadErrorOf("sweep: [{parameter: obstacle.height, values: [2, 3]}, {parameter: obstacle.diameter, values: [1.5, 2]}]\n"
                      "outputs: {plots: [{type: optimum_vs_parameter, x: obstacle.height}]}\n"),
              "");
}

TEST(Loader, TheStudyFilesLoad) {
    const std::string dir = std::string(HOPPERLAB_SOURCE_DIR) + "/experiments/study/";
    for (const char* name : {"flowrate_vs_diameter.yaml", "flowrate_vs_height.yaml", "flowrate_vs_count.yaml",
                             "velocity_density.yaml", "snapshot_panel.yaml"})
        EXPECT_NO_THROW(loadExperiment(dir + name)) << name;
    const Experiment e = loadExperiment(dir + "optimum_vs_angle.yaml");
    EXPECT_EQ(e.run.samples, 32);
    EXPECT_DOUBLE_EQ(e.run.duration, 60.0);
    ASSERT_EQ(e.sweep.size(), 2u);
    ASSERT_TRUE(e.sweep[1].isUnion());
    EXPECT_EQ(e.pointCount(), 7 * e.sweep[1].size());
    EXPECT_FALSE(e.sceneAt(0).hopper.obstacle);  // theta = 26 deg without obstacle
}

// The best reading at study fidelity: one file per disc friction and angle,
// each the open hopper, 11 diameters and 13 heights, 16 samples of 60 s.
TEST(Loader, TheBestReadingFilesLoad) {
    const std::string dir = std::string(HOPPERLAB_SOURCE_DIR) + "/experiments/study/best_reading/";
    for (const char* mu : {"0.2", "0.3"})
        for (int theta : {26, 30, 35, 40, 45, 50, 55}) {
            const std::string name = std::string("mu") + mu + "_theta" + std::to_string(theta) + ".yaml";
            const Experiment e = loadExperiment(dir + name);
            EXPECT_EQ(e.pointCount(), 25) << name;
            EXPECT_EQ(e.run.samples, 16) << name;
            EXPECT_DOUBLE_EQ(e.run.duration, 60.0) << name;
            EXPECT_DOUBLE_EQ(e.scene.hopper.angleDeg, theta) << name;
            EXPECT_DOUBLE_EQ(e.scene.contact.friction, std::stod(mu)) << name;
            EXPECT_DOUBLE_EQ(e.scene.hopper.wallThickness, 0.1585) << name;
            EXPECT_EQ(e.scene.refill, RefillMode::Rest) << name;
            EXPECT_EQ(e.scene.contact.dampingMass, DampingMass::Particle) << name;
        }
}

TEST(Loader, TheShippedExperimentsLoad) {
    const Experiment e = loadExperiment(std::string(HOPPERLAB_SOURCE_DIR) + "/experiments/default.yaml");
    EXPECT_EQ(e.pointCount(), 2);
    EXPECT_FALSE(e.sceneAt(0).hopper.obstacle.has_value());
    EXPECT_DOUBLE_EQ(e.sceneAt(1).hopper.obstacle->diameter, 2.0);
}

}  // namespace
}  // namespace hopperlab
