// Bad input comes back as false with a message that says what is wrong.

#include <gtest/gtest.h>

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
