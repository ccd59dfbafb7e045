// Whole figures against reference images in assets/golden (tolerance and
// update command in GoldenImage.h).

#include <gtest/gtest.h>

#include "GoldenImage.h"
#include "RenderTestApi.h"
#include "SyntheticHopper.h"

namespace hopperlab::render::testing {
namespace {

SnapshotStyle snapshotStyle() {
    SnapshotStyle style;
    style.width = 1600;
    style.height = 1200;
    style.speedMin = 0.0;
    style.speedMax = 5.0;
    return style;
}

TEST(Golden, SnapshotHopperWithObstacle) {
    const Api& api = renderApi();
    const SnapshotFrame frame = syntheticHopperFrame({.particles = 414, .caption = "D = 2 m, H = 3 m, θ = 30°"});
    Image image;
    std::string error;
    ASSERT_TRUE(api.snapshot(frame, snapshotStyle(), &image, nullptr, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "snapshot_hopper", image));
}

TEST(Golden, SnapshotDenseHeapAcrossPeriodicEdge) {
    const Api& api = renderApi();
    const SnapshotFrame frame = syntheticHopperFrame({.particles = 2185, .caption = "N = 2185"});
    Image image;
    std::string error;
    ASSERT_TRUE(api.snapshot(frame, snapshotStyle(), &image, nullptr, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "snapshot_dense", image));
}

TEST(Golden, PanelOfFourObstacleSizes) {
    const Api& api = renderApi();
    std::vector<SnapshotFrame> frames = {
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 0.0, .caption = "no obstacle"}),
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 1.8, .caption = "D = 1.8 m"}),
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 2.0, .caption = "D = 2 m"}),
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 3.0, .caption = "D = 3 m"}),
    };
    SnapshotStyle style = snapshotStyle();
    style.width = 2000;
    style.height = 1200;
    // The heap's scale: the jet's faster discs are clipped, and the colour
    // bar ends in a triangle labelled "≥ 3.5".
    style.speedMax = 3.5;
    Image image;
    std::string error;
    ASSERT_TRUE(api.panel(frames, style, &image, nullptr, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "panel_four_scenes", image));
}

TEST(Golden, FlowrateVersusDiameterPlot) {
    const Api& api = renderApi();
    Image image;
    std::string error;
    ASSERT_TRUE(api.plot(flowrateVersusDiameterPlot(), &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "plot_flowrate_vs_diameter", image));
}

TEST(Golden, VelocityDensityScatterPlot) {
    const Api& api = renderApi();
    Image image;
    std::string error;
    ASSERT_TRUE(api.plot(velocityDensityScatterPlot(), &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "plot_velocity_density", image));
}

TEST(Golden, LogLogErrorAgainstCostPlot) {
    const Api& api = renderApi();
    Image image;
    std::string error;
    ASSERT_TRUE(api.plot(errorVersusCostLogLogPlot(), &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "plot_log_log", image));
}

TEST(Golden, SemiLogSurvivalPlot) {
    const Api& api = renderApi();
    Image image;
    std::string error;
    ASSERT_TRUE(api.plot(survivalSemiLogPlot(), &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "plot_semi_log", image));
}

TEST(Golden, TextWithGreekAndSuperscripts) {
    const Api& api = renderApi();
    TextSpec spec;
    spec.width = 900;
    spec.height = 180;
    spec.pixelSize = 28;
    spec.lines = {"Flowrate Q = 21.4 ± 0.3 s⁻¹ at θ = 30°",
                  "density ρ = 6.0 m⁻², speed V = 3.1 m/s, D/d ≈ 6.3",
                  "αβγδ ΔΘΛΣΦΨΩ  x² y³ 10⁻⁵  −1.5 × 10⁴",
                  "The quick brown fox jumps over the lazy dog 0123456789"};
    Image image;
    std::string error;
    ASSERT_TRUE(api.text(spec, &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "text_unicode", image));
}

}  // namespace
}  // namespace hopperlab::render::testing
