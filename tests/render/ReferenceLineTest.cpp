// Reference lines of one colour stay apart by their dash patterns.

#include <gtest/gtest.h>

#include <cstdint>

#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

// One black reference line across a plain plot, no legend: the images of
// two dash patterns differ only along that line.
Image plotWithReferenceLine(int dashIndex) {
    PlotSpec spec;
    spec.width = 500;
    spec.height = 350;
    Series series;
    series.x = {0, 1};
    series.y = {0, 10};
    spec.series.push_back(series);
    spec.referenceLines.push_back({5.0, "", kBlackColor, dashIndex});
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().plot(spec, &image, &error)) << error;
    return image;
}

std::size_t darkPixels(const Image& image) {
    std::size_t n = 0;
    for (std::size_t k = 0; k + 3 < image.rgba.size(); k += 4)
        n += image.rgba[k] < 100 && image.rgba[k + 1] < 100 && image.rgba[k + 2] < 100;
    return n;
}

TEST(ReferenceLines, DashesDotsAndLongDashesDrawApart) {
    const Image dashes = plotWithReferenceLine(0), dots = plotWithReferenceLine(1),
                longDashes = plotWithReferenceLine(2), again = plotWithReferenceLine(kReferenceDashCount);
    EXPECT_NE(dashes.rgba, dots.rgba);
    EXPECT_NE(dashes.rgba, longDashes.rgba);
    EXPECT_NE(dots.rgba, longDashes.rgba);
    // The patterns repeat after kReferenceDashCount.
    EXPECT_EQ(dashes.rgba, again.rgba);
    // Dots ink less of the line than dashes, long dashes more.
    EXPECT_LT(darkPixels(dots), darkPixels(dashes));
    EXPECT_GT(darkPixels(longDashes), darkPixels(dashes));
}

}  // namespace
}  // namespace hopperlab::render::testing
