// Axes ticked by hand (PlotSpec::xTicks, yTicks): labelled where given and
// nowhere else, ticks outside the limits left out, bad ticks refused; the
// left margin holds the longest y label.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "InkProbe.h"
#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

// Two levels of a factor at x = -1 and +1, as the interaction plot draws them.
PlotSpec twoLevelPlot(std::vector<AxisTick> ticks) {
    PlotSpec spec;
    spec.width = 500;
    spec.height = 350;
    Series series;
    series.x = {-1, 1};
    series.y = {0, 10};
    spec.series.push_back(series);
    spec.xMin = -1.5;
    spec.xMax = 1.5;
    spec.xTicks = std::move(ticks);
    return spec;
}

TEST(AxisTicks, TicksGivenByHandReplaceTheRoundNumbers) {
    const Image automatic = drawPlot(twoLevelPlot({}));
    const Image byHand = drawPlot(twoLevelPlot({{-1.0, "low"}, {1.0, "high"}}));
    EXPECT_NE(automatic.rgba, byHand.rgba);
    // The labels are the ones given: other words draw other pixels.
    EXPECT_NE(byHand.rgba, drawPlot(twoLevelPlot({{-1.0, "keep"}, {1.0, "rest"}})).rgba);
}

TEST(AxisTicks, AHandTickOutsideTheLimitsIsLeftOut) {
    EXPECT_EQ(drawPlot(twoLevelPlot({{-1.0, "low"}, {1.0, "high"}})).rgba,
              drawPlot(twoLevelPlot({{-1.0, "low"}, {1.0, "high"}, {5.0, "beyond"}})).rgba);
}

TEST(AxisTicks, HandTicksOutOfOrderOrNotFiniteAreRefused) {
    for (const std::vector<AxisTick>& ticks :
         {std::vector<AxisTick>{{1.0, "high"}, {-1.0, "low"}}, std::vector<AxisTick>{{-1.0, "low"}, {-1.0, "again"}},
          std::vector<AxisTick>{{std::nan(""), "nan"}}}) {
        Image image;
        std::string error;
        EXPECT_FALSE(renderApi().plot(twoLevelPlot(ticks), &image, &error));
        EXPECT_NE(error.find("x tick"), std::string::npos) << error;
    }
}

// Categories up the y axis, as an effects plot draws them: rows 1 to 3,
// the effect along x.
PlotSpec categoryPlot(std::vector<AxisTick> ticks) {
    PlotSpec spec;
    spec.width = 700;
    spec.height = 500;
    Series series;
    series.kind = SeriesKind::Markers;
    series.x = {-2, 1, 3};
    series.y = {1, 2, 3};
    spec.series.push_back(series);
    spec.yMin = 0.5;
    spec.yMax = 3.5;
    spec.yTicks = std::move(ticks);
    return spec;
}

// The lines of text left of the axes (tick labels; the plot has no y label).
std::vector<PixelBox> yTickLabels(const Image& image, PixelBox* area) {
    *area = axesArea(image);
    EXPECT_FALSE(area->empty());
    return inkBlocks(image, {0, area->top, area->left - 3, area->bottom}, isDark, true);
}

TEST(AxisTicks, YTicksGivenByHandAreLabelledAtTheRowsOfTheirValues) {
    PixelBox area;
    const Image image = drawPlot(categoryPlot({{1.0, "G_D"}, {2.0, "wall r_w"}, {3.0, "μ_{w}"}}));
    const std::vector<PixelBox> labels = yTickLabels(image, &area);
    ASSERT_EQ(labels.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        // Value 1 + k, on an axis from 0.5 (bottom) to 3.5 (top).
        const double row = area.top + (3.5 - (1.0 + k)) / 3.0 * (area.bottom + 1 - area.top);
        const PixelBox& label = labels[2 - k];
        EXPECT_LT(label.top, row) << k;
        EXPECT_GT(label.bottom, row) << k;
    }
    // The round-number ticks (0.5 apart: six or more labels) are gone.
    PixelBox automaticArea;
    EXPECT_GT(yTickLabels(drawPlot(categoryPlot({})), &automaticArea).size(), 3u);
}

TEST(AxisTicks, TheLeftMarginHoldsTheLongestYLabel) {
    PixelBox shortArea, longArea;
    const std::vector<PixelBox> shortLabels = yTickLabels(drawPlot(categoryPlot({{1.0, "D"}, {2.0, "H"}})), &shortArea);
    const Image longImage = drawPlot(categoryPlot({{1.0, "D"}, {2.0, "obstacle height × wall friction μ_w"}}));
    const std::vector<PixelBox> longLabels = yTickLabels(longImage, &longArea);
    ASSERT_EQ(shortLabels.size(), 2u);
    ASSERT_EQ(longLabels.size(), 2u);
    EXPECT_GT(longArea.left, shortArea.left + 150);
    // The long label starts inside the image, a margin from its edge.
    EXPECT_GE(longLabels[0].left, 5);
    EXPECT_LT(longLabels[0].right, longArea.left);
}

TEST(AxisTicks, AYTickOutsideTheLimitsIsLeftOut) {
    EXPECT_EQ(drawPlot(categoryPlot({{1.0, "D"}, {2.0, "H"}})).rgba,
              drawPlot(categoryPlot({{1.0, "D"}, {2.0, "H"}, {7.0, "beyond"}})).rgba);
}

TEST(AxisTicks, BadYTicksAreRefusedNamingTheYTick) {
    for (const std::vector<AxisTick>& ticks :
         {std::vector<AxisTick>{{2.0, "H"}, {1.0, "D"}}, std::vector<AxisTick>{{1.0, "D"}, {1.0, "again"}},
          std::vector<AxisTick>{{std::nan(""), "nan"}}, std::vector<AxisTick>{{INFINITY, "inf"}}}) {
        Image image;
        std::string error;
        EXPECT_FALSE(renderApi().plot(categoryPlot(ticks), &image, &error));
        EXPECT_NE(error.find("y tick"), std::string::npos) << error;
    }
    // On a log axis a tick must be positive.
    PlotSpec log = categoryPlot({{0.0, "zero"}, {2.0, "H"}});
    log.yLog = true;
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().plot(log, &image, &error));
    EXPECT_NE(error.find("y tick 0 ('zero')"), std::string::npos) << error;
    EXPECT_NE(error.find("positive"), std::string::npos) << error;
}

}  // namespace
}  // namespace hopperlab::render::testing
