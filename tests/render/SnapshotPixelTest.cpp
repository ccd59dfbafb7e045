// Exact checks on snapshot pixels: discs take the colour map's colour for
// their speed and land where the layout says.

#include <gtest/gtest.h>

#include <cmath>

#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

SnapshotFrame emptyBox() {
    SnapshotFrame frame;
    frame.boxWidth = 12.0;
    frame.boxHeight = 32.0;
    frame.time = 1.0;
    return frame;
}

void addDisc(SnapshotFrame& frame, double x, double y, double radius, double speed) {
    frame.x.push_back(x);
    frame.y.push_back(y);
    frame.radius.push_back(radius);
    frame.speed.push_back(speed);
}

SnapshotStyle style() {
    SnapshotStyle s;
    s.width = 800;
    s.height = 1000;
    s.speedMin = 0.0;
    s.speedMax = 4.0;
    return s;
}

struct Rendered {
    Image image;
    SceneRect scene;
    int column(double x) const { return static_cast<int>(std::floor(scene.left + x * scene.pixelsPerMetre)); }
    int row(double y) const { return static_cast<int>(std::floor(scene.top + (32.0 - y) * scene.pixelsPerMetre)); }
};

Rendered render(const SnapshotFrame& frame) {
    Rendered out;
    SnapshotLayout layout;
    std::string error;
    EXPECT_TRUE(renderApi().snapshot(frame, style(), &out.image, &layout, &error)) << error;
    EXPECT_EQ(layout.scenes.size(), 1u);
    if (!layout.scenes.empty()) out.scene = layout.scenes[0];
    return out;
}

void expectColorNear(std::array<int, 3> actual, std::array<int, 3> expected, int tolerance) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[c], expected[c], tolerance) << "channel " << c;
    }
}

// matplotlib's viridis: 0.125 -> #472d7b, 0.875 -> #addc30. The renderer
// interpolates the 256-entry table linearly, matplotlib takes the nearest
// entry; they agree within 3/255.
TEST(SnapshotColours, FastAndSlowDiscsTakeTheirColourMapColours) {
    SnapshotFrame frame = emptyBox();
    addDisc(frame, 3.0, 10.0, 0.5, 0.5);  // t = 0.125 of [0, 4] m/s
    addDisc(frame, 9.0, 10.0, 0.5, 3.5);  // t = 0.875
    const Rendered r = render(frame);
    expectColorNear(pixelAt(r.image, r.column(3.0), r.row(10.0)), {71, 45, 123}, 3);
    expectColorNear(pixelAt(r.image, r.column(9.0), r.row(10.0)), {173, 220, 48}, 3);
}

TEST(SnapshotColours, SpeedsOutsideTheRangeAreClampedToItsEnds) {
    SnapshotFrame frame = emptyBox();
    addDisc(frame, 3.0, 10.0, 0.5, -2.0);
    addDisc(frame, 9.0, 10.0, 0.5, 40.0);
    const Rendered r = render(frame);
    expectColorNear(pixelAt(r.image, r.column(3.0), r.row(10.0)), {68, 1, 84}, 1);     // viridis(0)
    expectColorNear(pixelAt(r.image, r.column(9.0), r.row(10.0)), {253, 231, 37}, 1);  // viridis(1)
}

TEST(SnapshotGeometry, DiscCoversItsRadiusAndNoMore) {
    SnapshotFrame frame = emptyBox();
    addDisc(frame, 6.0, 8.0, 0.5, 2.0);
    const Rendered r = render(frame);
    const double radiusPixels = 0.5 * r.scene.pixelsPerMetre;
    ASSERT_GT(radiusPixels, 8.0);
    const int cx = r.column(6.0), cy = r.row(8.0);
    const std::array<int, 3> white{255, 255, 255};
    const std::array<int, 3> centre = pixelAt(r.image, cx, cy);
    EXPECT_NE(centre, white);
    // Two pixels inside the edge: fully the disc's colour; two outside: background.
    const int inside = static_cast<int>(radiusPixels) - 2, outside = static_cast<int>(std::ceil(radiusPixels)) + 2;
    for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        EXPECT_EQ(pixelAt(r.image, cx + dx * inside, cy + dy * inside), centre) << dx << "," << dy;
        EXPECT_EQ(pixelAt(r.image, cx + dx * outside, cy + dy * outside), white) << dx << "," << dy;
    }
    // The diagonal shows it is round, not a square: at 0.8 r along the
    // diagonal the disc is there, at 1.1 r it is not (a square would be).
    const int in = static_cast<int>(0.8 * radiusPixels / std::sqrt(2.0));
    const int out = static_cast<int>(std::ceil(1.1 * radiusPixels / std::sqrt(2.0))) + 1;
    EXPECT_EQ(pixelAt(r.image, cx + in, cy + in), centre);
    EXPECT_EQ(pixelAt(r.image, cx + out, cy + out), white);
}

TEST(SnapshotGeometry, DiscOnThePeriodicEdgeIsClippedToTheBox) {
    SnapshotFrame frame = emptyBox();
    addDisc(frame, 6.0, 0.0, 0.5, 2.0);  // centred on y = 0
    const Rendered r = render(frame);
    const int cx = r.column(6.0);
    const int boxBottomRow = r.row(0.0);
    const int quarter = static_cast<int>(0.25 * r.scene.pixelsPerMetre);
    EXPECT_NE(pixelAt(r.image, cx, boxBottomRow - quarter), (std::array<int, 3>{255, 255, 255}));
    // Below the box frame line, where the other half of the disc would be.
    EXPECT_EQ(pixelAt(r.image, cx, boxBottomRow + quarter), (std::array<int, 3>{255, 255, 255}));
}

TEST(SnapshotGeometry, ObstacleIsAGreyDisc) {
    SnapshotFrame frame = emptyBox();
    frame.obstacles.push_back({6.0, 19.0, 1.0});
    const Rendered r = render(frame);
    expectColorNear(pixelAt(r.image, r.column(6.0), r.row(19.0)), {140, 140, 140}, 0);
}

TEST(SnapshotGeometry, PanelScenesShareOneScaleLeftToRight) {
    std::vector<SnapshotFrame> frames(4, emptyBox());
    SnapshotLayout layout;
    Image image;
    std::string error;
    SnapshotStyle s = style();
    s.width = 1600;
    ASSERT_TRUE(renderApi().panel(frames, s, &image, &layout, &error)) << error;
    ASSERT_EQ(layout.scenes.size(), 4u);
    for (size_t i = 1; i < layout.scenes.size(); ++i) {
        EXPECT_DOUBLE_EQ(layout.scenes[i].pixelsPerMetre, layout.scenes[0].pixelsPerMetre);
        EXPECT_GT(layout.scenes[i].left, layout.scenes[i - 1].left + 12.0 * layout.scenes[0].pixelsPerMetre);
    }
    // The whole tall box fits in the image.
    EXPECT_GE(layout.scenes[0].top, 0.0);
    EXPECT_LE(layout.scenes[0].top + 32.0 * layout.scenes[0].pixelsPerMetre, s.height);
}

// Glyphs are copied from FreeType's bitmaps at whole pixels, not resampled.
// An em dash at 40 px is a stroke under 3 px thick: drawn crisply it
// touches at most 4 pixel rows and reaches full ink on at least 2 of them;
// any blur (filtering, a sub-pixel offset) spreads it and lightens it.
TEST(TextRendering, StrokesStayWithinAPixelOfTheirWidth) {
    TextSpec spec;
    spec.width = 300;
    spec.height = 80;
    spec.pixelSize = 40;
    spec.lines = {"———"};
    Image image;
    std::string error;
    ASSERT_TRUE(renderApi().text(spec, &image, &error)) << error;
    int inkedRows = 0, solidRows = 0;
    for (int row = 0; row < image.height; ++row) {
        int inked = 0, solid = 0;
        for (int column = 0; column < image.width; ++column) {
            const int red = pixelAt(image, column, row)[0];
            inked += red < 240;
            solid += red <= 34;  // the ink is (30, 30, 30)
        }
        inkedRows += inked > 0;
        solidRows += solid > 60;  // solid along the dashes, not just at a point
    }
    EXPECT_GE(solidRows, 2);
    EXPECT_LE(inkedRows, 4);
}

}  // namespace
}  // namespace hopperlab::render::testing
