// The golden comparison (ImageCompare.h) against real goldens perturbed the
// way a broken figure would be: a lost title, tick label, data point or
// disc, or a label moved. Each must fail; the renderer's own output, a
// 1-pixel shift and a 2x2 speck must pass.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ImageCompare.h"
#include "RenderTestApi.h"
#include "SyntheticHopper.h"

namespace hopperlab::render::testing {
namespace {

struct Box {
    int left, top, right, bottom;  // inclusive
};

Image golden(const std::string& name) {
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().readPng(std::string(HOPPERLAB_GOLDEN_DIR) + "/" + name + ".png", &image, &error))
        << error;
    return image;
}

std::uint8_t* at(Image& image, int x, int y) { return &image.rgba[4 * (static_cast<size_t>(y) * image.width + x)]; }

bool isInk(const Image& image, int x, int y) {
    const auto [r, g, b] = pixelAt(image, x, y);
    return std::min({r, g, b}) < 230;
}

// The bounding box of the ink (any non-white pixel) inside a rough box, so
// the perturbations follow a mark that moves by a few pixels; fails the test
// when the box holds no ink (the layout moved: fix the rough box).
Box inkBox(const Image& image, Box rough) {
    Box ink{rough.right, rough.bottom, rough.left, rough.top};
    int count = 0;
    for (int y = rough.top; y <= rough.bottom; ++y)
        for (int x = rough.left; x <= rough.right; ++x)
            if (isInk(image, x, y)) {
                ++count;
                ink = {std::min(ink.left, x), std::min(ink.top, y), std::max(ink.right, x), std::max(ink.bottom, y)};
            }
    EXPECT_GT(count, 20) << "no mark in columns " << rough.left << "-" << rough.right << ", rows " << rough.top
                         << "-" << rough.bottom;
    return ink;
}

void fill(Image& image, Box box, std::array<std::uint8_t, 3> rgb = {255, 255, 255}) {
    for (int y = std::max(0, box.top); y <= std::min(image.height - 1, box.bottom); ++y)
        for (int x = std::max(0, box.left); x <= std::min(image.width - 1, box.right); ++x)
            std::copy(rgb.begin(), rgb.end(), at(image, x, y));
}

void fillCircle(Image& image, double cx, double cy, double radius) {
    for (int y = std::max(0, int(cy - radius) - 1); y <= std::min(image.height - 1, int(cy + radius) + 1); ++y)
        for (int x = std::max(0, int(cx - radius) - 1); x <= std::min(image.width - 1, int(cx + radius) + 1); ++x)
            if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius) std::fill_n(at(image, x, y), 3, 255);
}

// Erase a box with a pixel of margin (the anti-aliased rim).
Image erased(Image image, Box box) {
    fill(image, {box.left - 1, box.top - 1, box.right + 1, box.bottom + 1});
    return image;
}

Image shifted(Image image, Box box, int dx) {
    const Image original = image;
    fill(image, {box.left - 1, box.top - 1, box.right + 1, box.bottom + 1});
    for (int y = box.top - 1; y <= box.bottom + 1; ++y)
        for (int x = box.left - 1; x <= box.right + 1; ++x) {
            const std::uint8_t* from = &original.rgba[4 * (static_cast<size_t>(y) * original.width + x)];
            std::copy(from, from + 3, at(image, x + dx, y));
        }
    return image;
}

// Fails, and names a region at least `pixels` large inside `where`. The
// perturbed image and its difference image go to the test output folder
// (<test name>.perturbed.png, .diff.png) to be looked at.
void expectCaught(const Image& reference, const Image& perturbed, Box where, size_t pixels) {
    const ImageDifference d = compareImages(reference, perturbed);
    const std::string stem = std::string(HOPPERLAB_TEST_OUTPUT_DIR) + "/" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(HOPPERLAB_TEST_OUTPUT_DIR);
    renderApi().writePng(stem + ".perturbed.png", perturbed, nullptr);
    renderApi().writePng(stem + ".diff.png", differenceImage(reference, d), nullptr);
    ASSERT_FALSE(d.matches());
    const ChangedRegion& r = d.regions.front();
    EXPECT_GE(r.pixels, pixels) << d.describeLargest();
    EXPECT_GE(r.left, where.left - 3);
    EXPECT_LE(r.right, where.right + 3);
    EXPECT_GE(r.top, where.top - 3);
    EXPECT_LE(r.bottom, where.bottom + 3);
}

// plot_flowrate_vs_diameter (GoldenTest's FlowrateVersusDiameterPlot),
// 1000 x 700: rough boxes around its marks.
const Box kTitle{150, 2, 850, 44};
const Box kTickLabel125{190, 634, 250, 660};     // "1.25" under the x axis
const Box kXAxisLabel{300, 661, 700, 699};       // "obstacle diameter D (m)"
const Box kPointAt3{924, 292, 946, 418};         // theta = 30, D = 3: marker and error bar

TEST(GoldenSensitivity, TheRendererOwnPlotMatches) {
    Image image;
    std::string error;
    ASSERT_TRUE(renderApi().plot(flowrateVersusDiameterPlot(), &image, &error)) << error;
    const ImageDifference d = compareImages(golden("plot_flowrate_vs_diameter"), image);
    EXPECT_TRUE(d.matches()) << d.describeLargest();
}

TEST(GoldenSensitivity, AOnePixelShiftAndASpeckPass) {
    const Image reference = golden("plot_flowrate_vs_diameter");
    Image moved = reference;
    for (int y = 0; y < moved.height; ++y)
        for (int x = moved.width - 1; x > 0; --x) std::copy_n(at(moved, x - 1, y), 3, at(moved, x, y));
    EXPECT_TRUE(compareImages(reference, moved).matches()) << compareImages(reference, moved).describeLargest();
    // 2x2 black in a white stretch of the axes is at the limit; 3x3 is past it.
    Image speck = reference;
    fill(speck, {500, 600, 501, 601}, {0, 0, 0});
    EXPECT_TRUE(compareImages(reference, speck).matches());
    fill(speck, {500, 600, 502, 602}, {0, 0, 0});
    EXPECT_FALSE(compareImages(reference, speck).matches());
}

TEST(GoldenSensitivity, AnErasedTitleFails) {
    const Image reference = golden("plot_flowrate_vs_diameter");
    const Box title = inkBox(reference, kTitle);
    expectCaught(reference, erased(reference, title), title, 50);  // one glyph is a region
}

TEST(GoldenSensitivity, AnErasedTickLabelFails) {
    const Image reference = golden("plot_flowrate_vs_diameter");
    const Box label = inkBox(reference, kTickLabel125);
    expectCaught(reference, erased(reference, label), label, 30);
}

TEST(GoldenSensitivity, AnAxisLabelMovedTwentyPixelsFails) {
    const Image reference = golden("plot_flowrate_vs_diameter");
    const Box label = inkBox(reference, kXAxisLabel);
    expectCaught(reference, shifted(reference, label, 20), {label.left, label.top, label.right + 20, label.bottom},
                 50);
}

TEST(GoldenSensitivity, AnErasedDataPointWithItsErrorBarFails) {
    const Image reference = golden("plot_flowrate_vs_diameter");
    const Box point = inkBox(reference, kPointAt3);
    expectCaught(reference, erased(reference, point), point, 40);
}

// Renders the synthetic scene to learn where it lands, and checks that the
// render is the golden.
SnapshotLayout placed(const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style, const Image& reference) {
    Image image;
    SnapshotLayout layout;
    std::string error;
    const bool ok = frames.size() == 1 ? renderApi().snapshot(frames[0], style, &image, &layout, &error)
                                       : renderApi().panel(frames, style, &image, &layout, &error);
    EXPECT_TRUE(ok) << error;
    const ImageDifference d = compareImages(reference, image);
    EXPECT_TRUE(d.matches()) << "the unperturbed render: " << d.describeLargest();
    return layout;
}

SnapshotStyle goldenStyle(int width, double speedMax) {
    SnapshotStyle style;  // as in GoldenTest.cpp
    style.width = width;
    style.height = 1200;
    style.speedMin = 0.0;
    style.speedMax = speedMax;
    return style;
}

Box discBox(const SceneRect& s, double boxHeight, double x, double y, double r) {
    const double cx = s.left + x * s.pixelsPerMetre, cy = s.top + (boxHeight - y) * s.pixelsPerMetre,
                 rp = r * s.pixelsPerMetre;
    return {int(cx - rp), int(cy - rp), int(cx + rp), int(cy + rp)};
}

TEST(GoldenSensitivity, ErasedJetDiscsFail) {
    const Image reference = golden("snapshot_hopper");
    const SnapshotFrame frame = syntheticHopperFrame({.particles = 414, .caption = "D = 2 m, H = 3 m, θ = 30°"});
    const SceneRect s = placed({frame}, goldenStyle(1600, 5.0), reference).scenes.at(0);
    Image perturbed = reference;
    Box jet{reference.width, reference.height, 0, 0};
    int discs = 0;
    for (size_t i = 0; i < frame.x.size(); ++i) {
        if (!(frame.y[i] < 15.8 && frame.y[i] > 1.0)) continue;  // below the neck, not the stray one at the edge
        const Box b = discBox(s, frame.boxHeight, frame.x[i], frame.y[i], frame.radius[i]);
        fillCircle(perturbed, 0.5 * (b.left + b.right + 1), 0.5 * (b.top + b.bottom + 1),
                   frame.radius[i] * s.pixelsPerMetre + 1.5);
        jet = {std::min(jet.left, b.left), std::min(jet.top, b.top), std::max(jet.right, b.right),
               std::max(jet.bottom, b.bottom)};
        ++discs;
    }
    ASSERT_GT(discs, 20);
    expectCaught(reference, perturbed, jet, 50);
    // One disc alone fails too.
    Image one = reference;
    const size_t i = std::find_if(frame.y.begin(), frame.y.end(), [](double y) { return y < 15.0 && y > 1.0; }) -
                     frame.y.begin();
    const Box b = discBox(s, frame.boxHeight, frame.x[i], frame.y[i], frame.radius[i]);
    fillCircle(one, 0.5 * (b.left + b.right + 1), 0.5 * (b.top + b.bottom + 1), frame.radius[i] * s.pixelsPerMetre + 1.5);
    expectCaught(reference, one, b, 40);
}

TEST(GoldenSensitivity, AGroupOfHeapDiscsPaintedOverFails) {
    const Image reference = golden("snapshot_dense");
    const SnapshotFrame frame = syntheticHopperFrame({.particles = 2185, .caption = "N = 2185"});
    const SceneRect s = placed({frame}, goldenStyle(1600, 5.0), reference).scenes.at(0);
    // Seven discs around the one nearest (5 m, 21 m) painted the colour of
    // the slowest speed, as a wrong colour scale would.
    size_t centre = 0;
    for (size_t i = 0; i < frame.x.size(); ++i)
        if (std::hypot(frame.x[i] - 5, frame.y[i] - 21) < std::hypot(frame.x[centre] - 5, frame.y[centre] - 21))
            centre = i;
    std::array<std::uint8_t, 3> slow{};
    std::string error;
    ASSERT_TRUE(renderApi().colorMapLookup("viridis", 0.0, &slow, &error)) << error;
    Image perturbed = reference;
    Box group{reference.width, reference.height, 0, 0};
    for (size_t i = 0; i < frame.x.size(); ++i) {
        if (std::hypot(frame.x[i] - frame.x[centre], frame.y[i] - frame.y[centre]) > 3.5 * frame.radius[i]) continue;
        const Box b = discBox(s, frame.boxHeight, frame.x[i], frame.y[i], 0.7 * frame.radius[i]);
        fill(perturbed, b, slow);
        group = {std::min(group.left, b.left), std::min(group.top, b.top), std::max(group.right, b.right),
                 std::max(group.bottom, b.bottom)};
    }
    const ImageDifference d = compareImages(reference, perturbed);
    EXPECT_FALSE(d.matches());
    EXPECT_GE(d.regions.at(0).pixels, 30u) << d.describeLargest();
}

TEST(GoldenSensitivity, TheLargestObstacleOfAPanelErasedFails) {
    const Image reference = golden("panel_four_scenes");
    std::vector<SnapshotFrame> frames = {
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 0.0, .caption = "no obstacle"}),
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 1.8, .caption = "D = 1.8 m"}),
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 2.0, .caption = "D = 2 m"}),
        syntheticHopperFrame({.particles = 414, .obstacleDiameter = 3.0, .caption = "D = 3 m"}),
    };
    const SceneRect s = placed(frames, goldenStyle(2000, 3.5), reference).scenes.at(3);
    const Disc& o = frames[3].obstacles.at(0);
    const Box b = discBox(s, frames[3].boxHeight, o.x, o.y, o.radius);
    Image perturbed = reference;
    fillCircle(perturbed, s.left + o.x * s.pixelsPerMetre, s.top + (frames[3].boxHeight - o.y) * s.pixelsPerMetre,
               o.radius * s.pixelsPerMetre + 1.5);
    expectCaught(reference, perturbed, b, 500);
}

}  // namespace
}  // namespace hopperlab::render::testing
