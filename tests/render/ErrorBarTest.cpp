// Error bars are drawn over the markers, with caps wider than a marker: an
// error smaller than the marker still shows, as a cap each side of it.

#include <gtest/gtest.h>

#include <string>

#include "InkProbe.h"
#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

constexpr int kBlue = 0, kVermillion = 1;

Series point(double x, double y, int color, std::vector<double> yerr = {}) {
    Series s;
    s.kind = SeriesKind::Markers;
    s.x = {x};
    s.y = {y};
    s.yerr = std::move(yerr);
    s.colorIndex = color;
    s.markerIndex = 0;  // circle
    return s;
}

PlotSpec plotOf(std::vector<Series> series) {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.xMin = 0.0;
    spec.xMax = 10.0;
    spec.yMin = 0.0;
    spec.yMax = 10.0;
    spec.series = std::move(series);
    return spec;
}

// Mostly vermillion (213, 94, 0): a marker or an error bar of that colour.
bool vermillion(const Image& image, int column, int row) {
    const auto rgb = pixelAt(image, column, row);
    return rgb[0] - rgb[2] > 80;
}

TEST(ErrorBars, AnErrorSmallerThanTheMarkerShowsACapEachSide) {
    // 0.05 on an axis of 10 over about 600 px: 3 px, inside a 7 px marker.
    const Image bare = drawPlot(plotOf({point(5, 5, kVermillion)}));
    const Image withError = drawPlot(plotOf({point(5, 5, kVermillion, {0.05})}));
    const PixelBox marker = boundingBox(bare, wholeImage(bare), vermillion);
    ASSERT_FALSE(marker.empty());
    const PixelBox all = boundingBox(withError, wholeImage(withError), vermillion);
    // The error bar stays inside the marker's height but its caps stick out
    // left and right of it.
    EXPECT_GE(all.top, marker.top);
    EXPECT_LE(all.bottom, marker.bottom);
    EXPECT_LE(all.left, marker.left - 1);
    EXPECT_GE(all.right, marker.right + 1);
    // Two caps: the ink beside the marker lies in two separate rows.
    const PixelBox leftOfMarker{0, 0, marker.left - 1, withError.height - 1};
    EXPECT_EQ(inkBlocks(withError, leftOfMarker, vermillion, true).size(), 2u);
    const PixelBox rightOfMarker{marker.right + 1, 0, withError.width - 1, withError.height - 1};
    EXPECT_EQ(inkBlocks(withError, rightOfMarker, vermillion, true).size(), 2u);
}

TEST(ErrorBars, AreDrawnOverTheMarkers) {
    // A blue point at y = 8 whose bar (4 to 12) runs through a vermillion
    // marker at y = 5: at that marker's centre the bar shows.
    const Image image = drawPlot(plotOf({point(5, 5, kVermillion), point(5, 8, kBlue, {4.0})}));
    const Image alone = drawPlot(plotOf({point(5, 5, kVermillion)}));
    const PixelBox marker = boundingBox(alone, wholeImage(alone), vermillion);
    ASSERT_FALSE(marker.empty());
    // Along the marker's middle row, inside its rim: a pixel of the blue bar,
    // and vermillion marker beside it.
    const int row = (marker.top + marker.bottom) / 2;
    int bar = -1;
    for (int column = marker.left + 2; column <= marker.right - 2 && bar < 0; ++column) {
        const auto rgb = pixelAt(image, column, row);
        if (rgb[0] < rgb[2]) bar = column;
    }
    ASSERT_GE(bar, 0);
    EXPECT_EQ(pixelAt(image, bar + 4, row), (std::array<int, 3>{213, 94, 0}));
}

}  // namespace
}  // namespace hopperlab::render::testing
