// A reference line with a half-width (ReferenceLine::halfWidth) gets a
// translucent band behind the data, the axes' limits hold the band, and its
// legend entry shows the dashes over a patch of the band.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "InkProbe.h"
#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

constexpr int kBlue = 0, kVermillion = 1;

// y from 0 to 10 over x from 0 to 10: two flat curves at y = 2 and 8, a
// vermillion marker at (5, 5.5), and a blue reference line at y = 5.
PlotSpec bandPlot(double halfWidth, const std::string& label = "") {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.xMin = 0.0;
    spec.xMax = 10.0;
    spec.yMin = 0.0;
    spec.yMax = 10.0;
    for (double y : {2.0, 8.0}) {
        Series curve;
        curve.kind = SeriesKind::Line;
        curve.x = {0, 10};
        curve.y = {y, y};
        curve.colorIndex = kBlackColor;
        spec.series.push_back(curve);
    }
    Series point;
    point.kind = SeriesKind::Markers;
    point.x = {5.0};
    point.y = {5.5};
    point.colorIndex = kVermillion;
    spec.series.push_back(point);
    spec.referenceLines.push_back({5.0, label, kBlue, 1, halfWidth});
    return spec;
}

// The pixel of data point (x, y) on axes running from 0 to 10 both ways.
std::array<int, 3> at(const Image& image, const PixelBox& area, double x, double y) {
    const int column = static_cast<int>(area.left + x / 10.0 * (area.right + 1 - area.left));
    const int row = static_cast<int>(area.top + (10.0 - y) / 10.0 * (area.bottom + 1 - area.top));
    return pixelAt(image, column, row);
}

// The band's blue (0, 114, 178) laid lightly over white: red lowered most,
// then green, blue least; far from white and from the line's full colour.
bool bandTinted(std::array<int, 3> rgb) {
    return rgb[0] > 150 && rgb[0] < 235 && rgb[0] < rgb[1] && rgb[1] < rgb[2] && rgb[2] > 220;
}

TEST(ReferenceBands, ABandIsDrawnBetweenTheCurvesBehindTheData) {
    const Image band = drawPlot(bandPlot(1.0)), none = drawPlot(bandPlot(0.0));
    const PixelBox area = axesArea(band);
    ASSERT_FALSE(area.empty());
    // Inside the band, off the dotted line: tinted; without the band white.
    EXPECT_TRUE(bandTinted(at(band, area, 3.0, 5.6))) << at(band, area, 3.0, 5.6)[0];
    EXPECT_TRUE(bandTinted(at(band, area, 3.0, 4.3)));
    EXPECT_EQ(at(none, area, 3.0, 5.6), (std::array<int, 3>{255, 255, 255}));
    // Across the whole width of the axes, and no further than y ± halfWidth.
    EXPECT_TRUE(bandTinted(pixelAt(band, area.left, (area.top + area.bottom) / 2 - 10)));
    EXPECT_TRUE(bandTinted(pixelAt(band, area.right, (area.top + area.bottom) / 2 - 10)));
    EXPECT_EQ(at(band, area, 3.0, 6.2), (std::array<int, 3>{255, 255, 255}));
    EXPECT_EQ(at(band, area, 3.0, 3.8), (std::array<int, 3>{255, 255, 255}));
    // The marker inside the band keeps its own colour: the band is behind it.
    EXPECT_EQ(at(band, area, 5.0, 5.5), (std::array<int, 3>{213, 94, 0}));
    EXPECT_EQ(at(band, area, 5.0, 5.5), at(none, area, 5.0, 5.5));
}

TEST(ReferenceBands, DefaultLimitsHoldTheBand) {
    // No limits given, the band reaching beyond the data both ways.
    PlotSpec spec = bandPlot(8.0);
    spec.yMin.reset();
    spec.yMax.reset();
    const Image image = drawPlot(spec);
    const PixelBox area = axesArea(image);
    ASSERT_FALSE(area.empty());
    // Between the x ticks, which reach in from the top and bottom edges.
    const int column = area.left + (area.right - area.left) * 35 / 100;
    // A white margin inside the frame at top and bottom, the band between.
    EXPECT_TRUE(isWhite(image, column, area.top + 3));
    EXPECT_TRUE(isWhite(image, column, area.bottom - 3));
    EXPECT_TRUE(bandTinted(pixelAt(image, column, area.top + (area.bottom - area.top) / 10)));
    EXPECT_TRUE(bandTinted(pixelAt(image, column, area.bottom - (area.bottom - area.top) / 10)));
}

// In the swatch of the legend's only entry (its left part): rows the dashes
// cover, and whether the rows just above and below them are band-tinted.
struct Swatch {
    int dashRows = 0;
    bool tintedAbove = false, tintedBelow = false;
};

Swatch legendSwatch(const Image& image) {
    const PixelBox frame = legendFrame(image);
    EXPECT_FALSE(frame.empty());
    Swatch swatch;
    if (frame.empty()) return swatch;
    const PixelBox left{frame.left + 2, frame.top + 2, frame.left + frame.width() / 4, frame.bottom - 2};
    const auto dash = [](const Image& im, int column, int row) {
        const auto rgb = pixelAt(im, column, row);
        return rgb[2] > 120 && rgb[0] < 80;  // the line's blue (0, 114, 178)
    };
    const PixelBox dashes = boundingBox(image, left, dash);
    if (dashes.empty()) return swatch;
    swatch.dashRows = dashes.height();
    const auto tinted = [&](int row) {
        int n = 0;
        for (int column = dashes.left; column <= dashes.right; ++column) n += bandTinted(pixelAt(image, column, row));
        return n > dashes.width() / 2;
    };
    swatch.tintedAbove = tinted(dashes.top - 2);
    swatch.tintedBelow = tinted(dashes.bottom + 2);
    return swatch;
}

TEST(ReferenceBands, TheLegendShowsTheDashesOverAPatchOfTheBand) {
    const Swatch band = legendSwatch(drawPlot(bandPlot(1.0, "no obstacle ± s.e.")));
    const Swatch none = legendSwatch(drawPlot(bandPlot(0.0, "no obstacle")));
    EXPECT_GT(band.dashRows, 0);
    EXPECT_EQ(band.dashRows, none.dashRows);
    EXPECT_TRUE(band.tintedAbove);
    EXPECT_TRUE(band.tintedBelow);
    EXPECT_FALSE(none.tintedAbove);
    EXPECT_FALSE(none.tintedBelow);
}

TEST(ReferenceBands, ALogAxisBandReachingZeroRunsOutThroughTheBottom) {
    PlotSpec spec = bandPlot(0.0);
    spec.yLog = true;
    spec.yMin = 0.1;
    spec.yMax = 100.0;
    spec.referenceLines[0] = {1.0, "", kBlue, 1, 2.0};  // 1 ± 2: from below zero to 3
    const Image image = drawPlot(spec);
    const PixelBox area = axesArea(image);
    ASSERT_FALSE(area.empty());
    // Between the x ticks, which reach in from the top and bottom edges.
    const int column = area.left + (area.right - area.left) * 35 / 100;
    EXPECT_TRUE(bandTinted(pixelAt(image, column, area.bottom - 1)));
    EXPECT_TRUE(isWhite(image, column, area.top + 3));
}

}  // namespace
}  // namespace hopperlab::render::testing
