#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "results/Analysis.h"
#include "experiment/ExperimentLoader.h"
#include "figures/Figures.h"
#include "figures/ReferenceFlowrates.h"
#include "GoldenImage.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

// A D x theta sweep with made-up but smooth results: a flowrate peak over D
// above the no-obstacle level, and a band whose velocity falls with density.
StoredResults syntheticResults() {
    StoredResults r;
    r.experiment = parseExperiment(R"(
name: figures
scene: {obstacle: {diameter: 2, height: 3}}
run: {samples: 4, band: {snapshots: 30}}
sweep:
  - {parameter: hopper.angle, values: [30, 45]}
  - {parameter: obstacle.diameter, values: [none, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6]}
outputs:
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter, curves: hopper.angle}
    - {type: flowrate_vs_aperture, curves: hopper.angle}
    - {type: band_vs_parameter, x: obstacle.diameter}
    - {type: velocity_density}
)",
                                   "figures.yaml");
    const Experiment& e = r.experiment;
    r.points = e.pointCount();
    r.samples = 4;
    r.snapshots = 30;
    // 0.25 s apart: the velocity-density cloud averages windows of four.
    for (int b = 0; b < r.snapshots; ++b) r.snapshotTimes.push_back(10.0 + 0.25 * b);
    for (int k = 0; k < r.points; ++k) {
        const SceneDef s = e.sceneAt(k);
        const double base = s.hopper.angleDeg == 30 ? 110.0 : 95.0;
        const double D = s.hopper.obstacle ? s.hopper.obstacle->diameter : 0.0;
        const double q = s.hopper.obstacle ? base + 8.0 * std::exp(-std::pow(D - 1.6, 2) / 0.3) - 3.0 : base;
        r.flowrateMean.push_back(q);
        r.flowrateStderr.push_back(0.8 + 0.2 * D);
        r.apertureOverD.push_back(Hopper(s.hopper).aperture() / 0.317);
        double rhoSum = 0, vSum = 0;
        for (int j = 0; j < r.samples; ++j) {
            r.flowrateSamples.push_back(q + (j - 1.5));
            for (int b = 0; b < r.snapshots; ++b) {
                // Zones in D: the band empties and speeds up past D = 1.5, then recovers past 2.2.
                const double zone = D == 0.0 ? 0.0 : D < 1.5 ? 0.0 : D < 2.2 ? (D - 1.5) : 0.7 - 0.5 * (D - 2.2);
                const double rho = 5.0 * ((b * 7 + j * 3) % 6) + 5.0 * ((b + j) % 2) * (1.0 - zone);
                const double v = (rho < 14.0 ? 9.5 - 0.05 * rho : 8.8 - 0.3 * (rho - 14.0)) + 1.5 * zone +
                                 0.3 * std::sin(b + j + k);
                r.bandDensity.push_back(rho);
                r.bandVelocity.push_back(rho > 0 ? v : NAN);
                rhoSum += rho;
                if (rho > 0) vSum += v;
            }
        }
        r.bandDensityMean.push_back(rhoSum / (r.samples * r.snapshots));
        r.bandVelocityMean.push_back(vSum / (r.samples * r.snapshots * 5.0 / 6.0));
        r.hydrodynamicFlowrate.push_back(q - 1.0 - 0.5 * D);
    }
    return r;
}

TEST(Figures, EveryPlotTypeMatchesItsGolden) {
    const testing::ScratchFolder dir("figures");
    const std::vector<std::string> written = writePlots(syntheticResults(), dir.string());
    const std::vector<std::string> expected = {
        "flowrate_vs_obstacle_diameter.png", "flowrate_vs_aperture.png",
        "band_vs_obstacle_diameter_velocity.png", "band_vs_obstacle_diameter_density.png",
        "band_vs_obstacle_diameter_flowrate.png", "velocity_density.png"};
    EXPECT_EQ(written, expected);
    const render::Api& api = renderer();
    for (const std::string& name : written) {
        render::Image image;
        std::string error;
        ASSERT_TRUE(api.readPng((dir / name).string(), &image, &error)) << error;
        EXPECT_TRUE(render::testing::matchesGolden(api, "experiment_" + name.substr(0, name.size() - 4), image));
    }
}

// theta x (D at H = 3 m | H at D = 2 m) with made-up samples: a flowrate
// peak over D and over H at each angle, the H peak past the scanned range
// at 50 degrees.
StoredResults syntheticUnionResults() {
    StoredResults r;
    r.experiment = parseExperiment(R"(
name: optimum
scene: {obstacle: {diameter: 2, height: 3}}
run: {samples: 4, band: {snapshots: 0}}
sweep:
  - {parameter: hopper.angle, values: [30, 40, 50]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6]}
      - {parameter: obstacle.height, from: 1.5, to: 5.0, step: 0.5}
outputs:
  plots:
    - {type: optimum_vs_parameter, x: hopper.angle}
    - {type: flowrate_vs_parameter, x: obstacle.height, curves: hopper.angle}
)",
                                   "optimum.yaml");
    const Experiment& e = r.experiment;
    r.points = e.pointCount();
    r.samples = 4;
    r.snapshots = 0;
    for (int k = 0; k < r.points; ++k) {
        const SceneDef s = e.sceneAt(k);
        const double theta = s.hopper.angleDeg;
        const double base = 120.0 - 0.6 * (theta - 30.0);
        const bool alongD = e.pointSettings(k)[1].member == 0;
        double q = base;
        if (s.hopper.obstacle && alongD)
            q = base - 4.0 + 9.0 * std::exp(-std::pow(s.hopper.obstacle->diameter - (1.5 + 0.01 * (theta - 30.0)), 2) / 0.3);
        else if (s.hopper.obstacle)
            q = base - 6.0 + 7.0 * std::exp(-std::pow(s.hopper.obstacle->height - (theta < 45 ? 3.0 + 0.05 * (theta - 30.0) : 6.0), 2) / 1.5);
        double sum = 0.0;
        for (int j = 0; j < r.samples; ++j) {
            const double v = q + 1.2 * std::sin(1.7 * k + 2.3 * j);
            r.flowrateSamples.push_back(v);
            sum += v;
        }
        r.flowrateMean.push_back(sum / r.samples);
        r.flowrateStderr.push_back(0.6);
        r.apertureOverD.push_back(Hopper(s.hopper).aperture() / 0.317);
        r.bandDensityMean.push_back(NAN);
        r.bandVelocityMean.push_back(NAN);
        r.hydrodynamicFlowrate.push_back(NAN);
    }
    return r;
}

TEST(Figures, TheOptimumAgainstTheAngleMatchesItsGoldens) {
    const testing::ScratchFolder dir("optimum");
    const StoredResults r = syntheticUnionResults();
    const ResultsAnalysis a = analyzeResults(r);
    // Over D and over H at each of the three angles.
    ASSERT_EQ(a.optima.size(), 6u);
    for (const OptimumSummary& o : a.optima) {
        EXPECT_EQ(o.held, o.parameter == "obstacle.diameter" ? "H = 3 m" : "D = 2 m");
        EXPECT_EQ(o.points, o.parameter == "obstacle.diameter" ? 9 : 8);
        EXPECT_TRUE(std::isfinite(o.noObstacle));
        EXPECT_GT(o.bestError, 0.0);
    }
    EXPECT_NEAR(a.optima[0].location, 1.5, 0.1);  // theta = 30, over D
    EXPECT_TRUE(a.optima[0].interior);
    EXPECT_FALSE(a.optima[5].interior);  // theta = 50, over H: past the range
    EXPECT_EQ(a.optima[5].location, 5.0);

    const std::vector<std::string> written = writePlots(r, a, dir.string());
    const std::vector<std::string> expected = {
        "optimum_vs_hopper_angle_flowrate.png", "optimum_vs_hopper_angle_location.png",
        "optimum_vs_hopper_angle_aperture.png", "flowrate_vs_obstacle_height.png"};
    EXPECT_EQ(written, expected);
    const render::Api& api = renderer();
    for (const std::string& name : written) {
        EXPECT_NE(plotCaption(r.experiment, name), "") << name;
        if (name.rfind("optimum", 0) != 0) continue;
        render::Image image;
        std::string error;
        ASSERT_TRUE(api.readPng((dir / name).string(), &image, &error)) << error;
        EXPECT_TRUE(render::testing::matchesGolden(api, "experiment_" + name.substr(0, name.size() - 4), image));
    }
}

TEST(Figures, CurvesAlongAUnionMemberTakeOnlyItsPointsAndTheNoObstacleLine) {
    const Experiment e = syntheticUnionResults().experiment;
    const std::vector<PointGroup> groups = groupPoints(e, {"obstacle.height"}, "obstacle.height");
    ASSERT_EQ(groups.size(), 3u);
    EXPECT_EQ(groups[0].label, "θ = 30°");
    // The no-obstacle point (of D's scan) and H's eight points.
    EXPECT_EQ(groups[0].points, (std::vector<int>{0, 10, 11, 12, 13, 14, 15, 16, 17}));
    // Against A/d the two scans are two curves.
    const std::vector<PointGroup> aperture = groupPoints(e, {"obstacle.diameter", "obstacle.height"});
    ASSERT_EQ(aperture.size(), 6u);
    EXPECT_EQ(aperture[0].label, "θ = 30°, D varied");
    EXPECT_EQ(aperture[0].reference, "θ = 30°");
    EXPECT_EQ(aperture[1].label, "θ = 30°, H varied");
}

// A reference with an x is a marker with its error bar, one without a line
// across the axes; both black and named by their label, after the curves.
TEST(Figures, ReferenceFlowratesAreAMarkerAtTheirXOrALineAcross) {
    render::PlotSpec spec;
    render::Series measured;
    measured.label = "flowrate Q";
    spec.series.push_back(measured);
    ReferenceFlowrate line{"published, no obstacle", 74.2, 0.1, std::nullopt};
    ReferenceFlowrate point{"published best over D", 77.8, 0.3, 1.9};
    addReferenceFlowrates(spec, {line, point});
    ASSERT_EQ(spec.referenceLines.size(), 1u);
    EXPECT_DOUBLE_EQ(spec.referenceLines[0].y, 74.2);
    EXPECT_EQ(spec.referenceLines[0].label, "published, no obstacle");
    EXPECT_EQ(spec.referenceLines[0].colorIndex, render::kBlackColor);
    ASSERT_EQ(spec.series.size(), 2u);
    const render::Series& s = spec.series[1];
    EXPECT_EQ(s.label, "published best over D");
    EXPECT_EQ(s.kind, render::SeriesKind::Markers);
    EXPECT_EQ(s.colorIndex, render::kBlackColor);
    ASSERT_EQ(s.x.size(), 1u);
    EXPECT_DOUBLE_EQ(s.x[0], 1.9);
    EXPECT_DOUBLE_EQ(s.y[0], 77.8);
    EXPECT_DOUBLE_EQ(s.yerr[0], 0.3);
}

// Several published lines, all black, stay apart by their dash patterns,
// none the plain dashes (0) of the measured no-obstacle lines, and carry
// their stated error as a band; several published markers stay apart by
// their shapes, none a curve's first three.
TEST(Figures, ReferenceLinesTakeOneDashPatternEach) {
    render::PlotSpec spec;
    addReferenceFlowrates(spec, {{"published: no obstacle", 74.2, 0.1, std::nullopt},
                                 {"published: best over D", 77.8, 0.3, 1.9},
                                 {"published: best over H", 85.7, 0.0, std::nullopt}});
    ASSERT_EQ(spec.referenceLines.size(), 2u);
    EXPECT_EQ(spec.referenceLines[0].dashIndex, 1);
    EXPECT_EQ(spec.referenceLines[1].dashIndex, 2);
    EXPECT_DOUBLE_EQ(spec.referenceLines[0].halfWidth, 0.1);
    EXPECT_DOUBLE_EQ(spec.referenceLines[1].halfWidth, 0.0);
}

TEST(Figures, ReferenceMarkersTakeOneShapeEach) {
    render::PlotSpec spec;
    std::vector<ReferenceFlowrate> published;
    for (int k = 0; k < 8; ++k) published.push_back({"published " + std::to_string(k), 70.0 + k, 0.1, 26.0});
    addReferenceFlowrates(spec, published);
    ASSERT_EQ(spec.series.size(), 8u);
    // Diamond, inverted, right- and left-pointing triangle, circle, square,
    // triangle: seven apart before the first shape comes round again.
    const int expected[] = {3, 4, 5, 6, 0, 1, 2, 3};
    for (int k = 0; k < 8; ++k) EXPECT_EQ(spec.series[std::size_t(k)].markerIndex, expected[k]) << k;
}

// Published markers (open, black) take the shapes no curve has chosen
// first, then those only filled curves use, last those of open curves.
TEST(Figures, ReferenceMarkersAvoidTheCurvesShapes) {
    render::PlotSpec spec;
    for (int k = 0; k < 6; ++k) {
        render::Series curve;
        curve.markerIndex = k;
        curve.fill = k == 5 ? render::MarkerFill::Open : render::MarkerFill::Filled;
        spec.series.push_back(curve);
    }
    render::Series unmarked;
    unmarked.kind = render::SeriesKind::Line;
    unmarked.markerIndex = 6;
    spec.series.push_back(unmarked);
    std::vector<ReferenceFlowrate> published;
    for (int k = 0; k < 3; ++k) published.push_back({"published " + std::to_string(k), 70.0 + k, 0.1, 26.0});
    addReferenceFlowrates(spec, published);
    ASSERT_EQ(spec.series.size(), 10u);
    // Left-pointing (unused: the line has no markers), then diamond and
    // inverted (filled curves'); the open right-pointing curve's shape last.
    EXPECT_EQ(spec.series[7].markerIndex, 6);
    EXPECT_EQ(spec.series[8].markerIndex, 3);
    EXPECT_EQ(spec.series[9].markerIndex, 4);
}

// The plot entry's references reach the figure: the same plot drawn with
// them differs from the one drawn without.
TEST(Figures, AFlowratePlotDrawsItsReferences) {
    StoredResults r = syntheticResults();
    r.experiment.outputs.plots.resize(1);
    ASSERT_EQ(r.experiment.outputs.plots[0].type, PlotType::FlowrateVsParameter);
    const fs::path out = fs::temp_directory_path() / "hopperlab_reference_plot";
    fs::remove_all(out);
    auto draw = [&](const std::string& name) {
        fs::create_directories(out / name);
        const std::vector<std::string> written = writePlots(r, (out / name).string());
        EXPECT_EQ(written.size(), 1u);
        std::ifstream in(out / name / written.at(0), std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string without = draw("without");
    r.experiment.outputs.plots[0].references = {{"published best", 120.0, 5.0, 1.9},
                                                {"published, no obstacle", 100.0, 0.0, std::nullopt}};
    const std::string with = draw("with");
    EXPECT_GT(without.size(), 1000u);
    EXPECT_NE(with, without);
    fs::remove_all(out);
}

TEST(Figures, RoundUpGivesOneTwoTwoAndAHalfOrFive) {
    EXPECT_DOUBLE_EQ(roundUp(21.3), 25.0);
    EXPECT_DOUBLE_EQ(roundUp(3.1), 5.0);
    EXPECT_DOUBLE_EQ(roundUp(0.18), 0.2);
    EXPECT_DOUBLE_EQ(roundUp(10.0), 10.0);
    EXPECT_DOUBLE_EQ(roundUp(0.0), 1.0);
}

TEST(Figures, TheSpeedScaleTopsOutAtATenthOfTheRoundStep) {
    EXPECT_DOUBLE_EQ(speedScaleTop(7.3), 8.0);
    EXPECT_DOUBLE_EQ(speedScaleTop(3.1), 3.5);
    EXPECT_NEAR(speedScaleTop(0.62), 0.7, 1e-12);
    EXPECT_DOUBLE_EQ(speedScaleTop(8.0), 8.0);
    EXPECT_DOUBLE_EQ(speedScaleTop(0.0), 1.0);
}

}  // namespace
}  // namespace hopperlab
