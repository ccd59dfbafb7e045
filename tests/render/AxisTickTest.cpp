// An x axis ticked by hand (PlotSpec::xTicks): labelled where given and
// nowhere else, ticks outside the limits left out, bad ticks refused.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

Image draw(const PlotSpec& spec) {
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().plot(spec, &image, &error)) << error;
    return image;
}

TEST(AxisTicks, TicksGivenByHandReplaceTheRoundNumbers) {
    const Image automatic = draw(twoLevelPlot({}));
    const Image byHand = draw(twoLevelPlot({{-1.0, "low"}, {1.0, "high"}}));
    EXPECT_NE(automatic.rgba, byHand.rgba);
    // The labels are the ones given: other words draw other pixels.
    EXPECT_NE(byHand.rgba, draw(twoLevelPlot({{-1.0, "keep"}, {1.0, "rest"}})).rgba);
}

TEST(AxisTicks, AHandTickOutsideTheLimitsIsLeftOut) {
    EXPECT_EQ(draw(twoLevelPlot({{-1.0, "low"}, {1.0, "high"}})).rgba,
              draw(twoLevelPlot({{-1.0, "low"}, {1.0, "high"}, {5.0, "beyond"}})).rgba);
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

}  // namespace
}  // namespace hopperlab::render::testing
