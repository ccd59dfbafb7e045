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

TEST(Golden, TextWithSubscripts) {
    const Api& api = renderApi();
    TextSpec spec;
    spec.width = 900;
    spec.height = 180;
    spec.pixelSize = 28;
    spec.lines = {"G_D, G_{H}, r_w = 0.1585 m, ρ_{c}, μ_w, mu0.3_theta26",
                  "Q_{open} = 21.4 s⁻¹, t_c = 2.5 s, A/d − r_w/d, θ_{1}",
                  "thin_wall, rw0.1585_wallsame_rest_mu0.3_particle, a_b_c"};
    Image image;
    std::string error;
    ASSERT_TRUE(api.text(spec, &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "text_subscripts", image));
}

// Every plot text with subscripts (title, both axis labels, y ticks given by
// hand, legend), a reference line with its band, and error bars smaller
// than the markers.
TEST(Golden, SubscriptsBandAndHandTickedYAxisPlot) {
    const Api& api = renderApi();
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.title = "Flowrate against wall radius r_w (μ_w = 0.5, ρ_{c} = 6.0 m⁻²)";
    spec.xLabel = "wall radius r_w (m)";
    spec.yLabel = "flowrate Q_{open} (s⁻¹)";
    const double q0 = 22.0;
    for (int k = 0; k < 2; ++k) {
        Series s;
        s.kind = SeriesKind::MarkersWithLine;
        s.label = k == 0 ? "G_D = 1.2, μ_w = 0.3" : "thin_wall, mu0.3_theta26";
        s.colorIndex = k;
        for (int i = 0; i <= 6; ++i) {
            const double rw = 0.05 + 0.025 * i;
            s.x.push_back(rw);
            s.y.push_back(q0 - (k == 0 ? 8.0 : 14.0) * rw + (k == 0 ? 0.6 : -1.4));
            // Below the markers' size for the first curve, above for the second.
            s.yerr.push_back(k == 0 ? 0.04 : 0.25 + 0.05 * i);
        }
        spec.series.push_back(s);
    }
    spec.referenceLines.push_back({q0, "no obstacle Q_{0} ± s.e.", kBlackColor, 0, 0.35});
    spec.yTicks = {{18.0, "18"}, {20.0, "20"}, {q0, "Q_{0}"}, {24.0, "24"}};
    Image image;
    std::string error;
    ASSERT_TRUE(api.plot(spec, &image, &error)) << error;
    EXPECT_TRUE(matchesGolden(api, "plot_subscripts_band", image));
}

}  // namespace
}  // namespace hopperlab::render::testing
