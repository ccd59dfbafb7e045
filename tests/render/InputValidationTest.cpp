// Bad input comes back as false with a message that says what is wrong.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

TEST(InputValidation, SnapshotRejectsParticleArraysOfDifferentLengths) {
    SnapshotFrame frame;
    frame.x = {1.0, 2.0};
    frame.y = {1.0, 2.0};
    frame.radius = {0.1, 0.1};
    frame.speed = {0.0};
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().snapshot(frame, SnapshotStyle{}, &image, nullptr, &error));
    EXPECT_NE(error.find("one entry per particle"), std::string::npos) << error;
}

TEST(InputValidation, SnapshotRejectsAnEmptyBox) {
    SnapshotFrame frame;
    frame.boxWidth = 0.0;
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().snapshot(frame, SnapshotStyle{}, &image, nullptr, &error));
    EXPECT_NE(error.find("positive"), std::string::npos) << error;
}

TEST(InputValidation, UnknownColourMapIsNamed) {
    SnapshotStyle style;
    style.colorMap = "rainbow-of-doom";
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().snapshot(SnapshotFrame{}, style, &image, nullptr, &error));
    EXPECT_NE(error.find("rainbow-of-doom"), std::string::npos) << error;
}

TEST(InputValidation, PlotRejectsErrorBarsOfTheWrongLength) {
    PlotSpec spec;
    Series series;
    series.label = "Q";
    series.x = {1, 2, 3};
    series.y = {1, 2, 3};
    series.yerr = {0.1, 0.1};
    spec.series.push_back(series);
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().plot(spec, &image, &error));
    EXPECT_NE(error.find("yerr has 2 values"), std::string::npos) << error;
}

TEST(InputValidation, PlotRejectsAnInvertedAxisRange) {
    PlotSpec spec;
    spec.yMin = 5.0;
    spec.yMax = 1.0;
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().plot(spec, &image, &error));
    EXPECT_NE(error.find("y axis"), std::string::npos) << error;
}

TEST(InputValidation, PlotRejectsALimitBeyondAllTheData) {
    PlotSpec spec;
    Series series;
    series.x = {1, 2, 3};
    series.y = {1, 2, 3};
    spec.series.push_back(series);
    spec.xMin = 10.0;  // the automatic maximum is about 3.1
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().plot(spec, &image, &error));
    EXPECT_NE(error.find("x axis limits"), std::string::npos) << error;
}

TEST(InputValidation, LogAxisRejectsANonPositiveLimit) {
    PlotSpec spec;
    spec.yLog = true;
    spec.yMin = 0.0;
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().plot(spec, &image, &error));
    EXPECT_NE(error.find("y axis is logarithmic"), std::string::npos) << error;
    EXPECT_NE(error.find("yMin"), std::string::npos) << error;
}

// A log plot of a short series, optionally with extra points that a log axis
// cannot show appended at the end (so they cannot break the line either).
PlotSpec logPlot(bool withUnshowable) {
    PlotSpec spec;
    spec.width = 500;
    spec.height = 350;
    spec.xLog = true;
    spec.yLog = true;
    Series series;
    series.label = "Q";
    series.x = {1, 10, 100};
    series.y = {0.5, 0.05, 0.005};
    series.yerr = {0.1, 0.01, 0.001};
    if (withUnshowable) {
        for (const auto& [x, y] : {std::pair{1000.0, 0.0}, std::pair{1000.0, -1.0}, std::pair{0.0, 0.01},
                                   std::pair{-5.0, 0.01}, std::pair{std::nan(""), 0.01}}) {
            series.x.push_back(x);
            series.y.push_back(y);
            series.yerr.push_back(0.001);
        }
    }
    spec.series.push_back(series);
    return spec;
}

TEST(InputValidation, LogAxesSkipOnlyThePointsTheyCannotShow) {
    Image plain, withUnshowable;
    std::string error;
    ASSERT_TRUE(renderApi().plot(logPlot(false), &plain, &error)) << error;
    ASSERT_TRUE(renderApi().plot(logPlot(true), &withUnshowable, &error)) << error;
    // Same limits, same marks: the skipped points leave no trace.
    EXPECT_EQ(plain.rgba, withUnshowable.rgba);
}

TEST(InputValidation, LogAxisLeavesOutAReferenceLineAtZero) {
    PlotSpec with = logPlot(false), without = logPlot(false);
    with.referenceLines.push_back({0.0, "zero", 2});
    with.verticalMarkers.push_back({-1.0, "negative", 3});
    Image a, b;
    std::string error;
    ASSERT_TRUE(renderApi().plot(with, &a, &error)) << error;
    ASSERT_TRUE(renderApi().plot(without, &b, &error)) << error;
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST(InputValidation, LogPlotWithNoShowableDataStillDraws) {
    PlotSpec spec;
    spec.yLog = true;
    Series series;
    series.x = {1, 2, 3};
    series.y = {0, -1, 0};
    spec.series.push_back(series);
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().plot(spec, &image, &error)) << error;
}

TEST(InputValidation, ImageSizeBeyondTheContextLimitIsRefused) {
    PlotSpec spec;
    spec.width = 40000;
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().plot(spec, &image, &error));
    EXPECT_NE(error.find("40000"), std::string::npos) << error;
}

}  // namespace
}  // namespace hopperlab::render::testing
