#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "experiment/ObstacleFit.h"

// The obstacle sizes `hopperlab optimize` may try: those the loader's
// geometric checks accept, found on the default hopper (neck W = 2 m,
// theta = 30 deg from the vertical, box 12 m x 32 m, thin walls), where
// they are known in closed form.
namespace hopperlab {
namespace {

const double kPi = std::acos(-1.0);

SceneDef defaultSceneWithObstacle() {
    SceneDef scene;
    scene.hopper.obstacle = ObstacleDef{};  // D = 2 m at H = 3 m
    return scene;
}

// A whole number of millimetres, to rounding.
bool onWholeMillimetre(double v) { return std::abs(v * 1000.0 - std::round(v * 1000.0)) < 1e-6; }

TEST(ObstacleFit, ARangeThatFitsStaysAsGiven) {
    const SceneDef scene = defaultSceneWithObstacle();
    const auto range = fittingRange(scene, *findSceneParameter("obstacle.diameter"), 1.0, 3.0);
    ASSERT_TRUE(range.has_value());
    EXPECT_EQ(range->first, 1.0);
    EXPECT_EQ(range->second, 3.0);
}

// At H = 3 m a disc of diameter D touches a wall when D/2 reaches the
// distance from its centre to the wall, (W/2) cos(theta) + H sin(theta):
// D = 4.732 m.
TEST(ObstacleFit, TheDiameterEndsOnTheLastWholeMillimetreBeforeTheWall) {
    const SceneDef scene = defaultSceneWithObstacle();
    const SceneParameter& d = *findSceneParameter("obstacle.diameter");
    const auto range = fittingRange(scene, d, 1.0, 20.0);
    ASSERT_TRUE(range.has_value());
    EXPECT_EQ(range->first, 1.0);
    const double theta = 30.0 * kPi / 180.0;
    const double touching = 2.0 * (1.0 * std::cos(theta) + 3.0 * std::sin(theta));
    EXPECT_LE(range->second, touching);
    EXPECT_GT(range->second, touching - 0.001);
    EXPECT_TRUE(onWholeMillimetre(range->second)) << range->second;
    EXPECT_TRUE(obstacleFits(scene, d, range->second));
    std::string why;
    EXPECT_FALSE(obstacleFits(scene, d, range->second + 0.001, &why));
    EXPECT_EQ(why, "overlaps a hopper wall");
}

// Over H at D = 3 m both ends narrow. Low down the disc meets a wall where
// D/2 reaches the distance to it, (W/2) cos(theta) + H sin(theta): at
// H = 1.268 m (the nearest point of the wall then lies above the neck's
// corner, not at it; a disc of D = W = 2 m passes the corners at every
// H > 0). At the top, H + D/2 may not pass the box's top, 16 m above the
// neck: H < 14.5 m.
TEST(ObstacleFit, TheHeightNarrowsNearTheNeckAndAtTheTop) {
    SceneDef scene = defaultSceneWithObstacle();
    scene.hopper.obstacle->diameter = 3.0;
    const SceneParameter& h = *findSceneParameter("obstacle.height");
    const auto range = fittingRange(scene, h, 0.1, 20.0);
    ASSERT_TRUE(range.has_value());
    const double theta = 30.0 * kPi / 180.0;
    const double lowest = (1.5 - 1.0 * std::cos(theta)) / std::sin(theta);
    EXPECT_GE(range->first, lowest);
    EXPECT_LT(range->first, lowest + 0.001);
    EXPECT_LT(range->second, 14.5);
    EXPECT_GT(range->second, 14.5 - 0.001 - 1e-9);
    EXPECT_TRUE(onWholeMillimetre(range->first)) << range->first;
    EXPECT_TRUE(onWholeMillimetre(range->second)) << range->second;
    std::string why;
    EXPECT_FALSE(obstacleFits(scene, h, range->first - 0.001, &why));
    EXPECT_EQ(why, "overlaps a hopper wall");
    EXPECT_FALSE(obstacleFits(scene, h, range->second + 0.001, &why));
    EXPECT_EQ(why, "reaches past the top of the box");
    // D = W: the disc clears the neck's corners however low it sits.
    scene.hopper.obstacle->diameter = 2.0;
    EXPECT_TRUE(obstacleFits(scene, h, 0.01));
}

TEST(ObstacleFit, NothingFitsAndNonPositiveSizesAreRefused) {
    const SceneDef scene = defaultSceneWithObstacle();
    const SceneParameter& d = *findSceneParameter("obstacle.diameter");
    EXPECT_FALSE(fittingRange(scene, d, 20.0, 30.0).has_value());
    std::string why;
    EXPECT_FALSE(obstacleFits(scene, d, 0.0, &why));
    EXPECT_EQ(why, "must be positive");
    EXPECT_FALSE(obstacleFits(scene, d, -1.0, &why));
    EXPECT_TRUE(obstacleFits(scene, d, 2.0, &why));
}

}  // namespace
}  // namespace hopperlab
