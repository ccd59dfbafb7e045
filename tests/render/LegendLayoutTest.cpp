// A legend taller than the image goes into columns, and where even columns
// are too little, data-point entries give way: its frame stays whole inside
// the image and the entries that say what the lines are stay listed.

#include <gtest/gtest.h>

#include <string>

#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

// A plot of `points` labelled marker series, a labelled fit line and a
// labelled vertical marker, all of them in the legend.
Image plotWithManyEntries(int points, int width, int height) {
    PlotSpec spec;
    spec.width = width;
    spec.height = height;
    for (int k = 0; k < points; ++k) {
        Series s;
        s.kind = SeriesKind::Markers;
        s.label = "point " + std::to_string(k);
        s.x = {double(k)};
        s.y = {double(k % 7)};
        spec.series.push_back(s);
    }
    Series fit;
    fit.kind = SeriesKind::Line;
    fit.label = "fit";
    fit.x = {0.0, double(points)};
    fit.y = {0.0, 6.0};
    spec.series.push_back(fit);
    spec.verticalMarkers.push_back({0.5 * points, "a long label for the vertical marker", -1});
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().plot(spec, &image, &error)) << error;
    return image;
}

// Rows holding a horizontal run of at least `length` pixels of the legend
// frame's grey (kLightGrey, 185): the frame's top and bottom edges.
int frameEdges(const Image& image, int length) {
    int edges = 0;
    for (int row = 0; row < image.height; ++row) {
        int run = 0, longest = 0;
        for (int column = 0; column < image.width; ++column) {
            const auto rgb = pixelAt(image, column, row);
            run = rgb == std::array<int, 3>{185, 185, 185} ? run + 1 : 0;
            longest = std::max(longest, run);
        }
        edges += longest >= length;
    }
    return edges;
}

TEST(LegendLayout, AFewEntriesKeepOneWholeFrame) {
    EXPECT_EQ(frameEdges(plotWithManyEntries(3, 700, 420), 60), 2);
}

TEST(LegendLayout, EntriesTallerThanTheImageGoIntoColumnsInsideIt) {
    // 42 rows of about 16 px do not fit in 420 px: one column would run off
    // the bottom, leaving only the frame's top edge in the image.
    EXPECT_EQ(frameEdges(plotWithManyEntries(40, 900, 420), 60), 2);
}

TEST(LegendLayout, TooManyEntriesForColumnsStillFitTheImage) {
    EXPECT_EQ(frameEdges(plotWithManyEntries(400, 700, 420), 60), 2);
}

}  // namespace
}  // namespace hopperlab::render::testing
