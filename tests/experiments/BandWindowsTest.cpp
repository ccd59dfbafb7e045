#include <gtest/gtest.h>

#include <cmath>

#include "results/Analysis.h"
#include "results/BandWindows.h"
#include "TinyExperiment.h"

// The band's windowed averages, behind the velocity-density cloud and the
// critical density: every expected number below is worked out by hand.
namespace hopperlab {
namespace {

// One point, two samples, five snapshots 0.5 s apart: a 1 s window holds two.
StoredResults fiveSnapshots() {
    StoredResults r;
    r.experiment = testing::tinyExperiment();
    r.points = 1;
    r.samples = 2;
    r.snapshots = 5;
    r.snapshotTimes = {10.0, 10.5, 11.0, 11.5, 12.0};
    // Sample 0: densities 5, 0 (empty band), 10, 15, 20 per m^2.
    // Sample 1: 5, 5, NaN (the sample failed there), 10, 0.
    r.bandDensity = {5, 0, 10, 15, 20, 5, 5, NAN, 10, 0};
    r.bandVelocity = {6, NAN, 4, 3, 2, 7, 5, NAN, 8, NAN};
    return r;
}

TEST(BandWindows, AverageWholeWindowsOfConsecutiveSnapshots) {
    const BandWindows w = bandWindows(fiveSnapshots(), 1.0);
    EXPECT_EQ(w.snapshotsPerWindow, 2);  // 1 s / 0.5 s
    EXPECT_DOUBLE_EQ(w.seconds, 1.0);
    // Sample 0, snapshots 0-1: rho (5 + 0) / 2 = 2.5, V the one with a disc, 6.
    //           snapshots 2-3: rho (10 + 15) / 2 = 12.5, V (4 + 3) / 2 = 3.5.
    //           snapshot 4 alone is a shorter last run: left out.
    // Sample 1, snapshots 0-1: rho 5, V (7 + 5) / 2 = 6.
    //           snapshots 2-3: a missing snapshot: left out.
    ASSERT_EQ(w.windows.size(), 3u);
    EXPECT_EQ(w.windows[0].sample, 0);
    EXPECT_DOUBLE_EQ(w.windows[0].density, 2.5);
    EXPECT_DOUBLE_EQ(w.windows[0].velocity, 6.0);
    EXPECT_DOUBLE_EQ(w.windows[1].density, 12.5);
    EXPECT_DOUBLE_EQ(w.windows[1].velocity, 3.5);
    EXPECT_EQ(w.windows[2].sample, 1);
    EXPECT_DOUBLE_EQ(w.windows[2].density, 5.0);
    EXPECT_DOUBLE_EQ(w.windows[2].velocity, 6.0);
    // Every snapshot with a density counts (9 of 10), and the empty ones among
    // them: sample 0's second, sample 1's last.
    EXPECT_EQ(w.snapshots, 9u);
    EXPECT_EQ(w.emptySnapshots, 2u);
}

TEST(BandWindows, AWindowWithNoDiscIsLeftOut) {
    StoredResults r = fiveSnapshots();
    r.bandDensity = {0, 0, 10, 10, 0, 0, 0, 0, 0, 0};
    r.bandVelocity = {NAN, NAN, 4, 2, NAN, NAN, NAN, NAN, NAN, NAN};
    const BandWindows w = bandWindows(r, 1.0);
    ASSERT_EQ(w.windows.size(), 1u);  // only sample 0's snapshots 2-3 saw a disc
    EXPECT_DOUBLE_EQ(w.windows[0].density, 10.0);
    EXPECT_DOUBLE_EQ(w.windows[0].velocity, 3.0);
    EXPECT_EQ(w.emptySnapshots, 8u);
}

TEST(BandWindows, TheWindowRoundsToWholeSnapshots) {
    // 1.2 s at 0.5 s spacing: round(2.4) = 2 snapshots, 1 s long.
    EXPECT_EQ(bandWindows(fiveSnapshots(), 1.2).snapshotsPerWindow, 2);
    EXPECT_DOUBLE_EQ(bandWindows(fiveSnapshots(), 1.2).seconds, 1.0);
    // Shorter than the spacing: one snapshot per window, every snapshot its own.
    EXPECT_EQ(bandWindows(fiveSnapshots(), 0.1).snapshotsPerWindow, 1);
}

// The critical density is the break of V(rho) through the points' time
// averages: six scenes on two lines meeting at rho = 8 (V = 8 below,
// falling by 0.5 per m^-2 above) give back that break and both slopes.
TEST(VelocityDensity, TheCriticalDensityIsTheBreakThroughThePointsAverages) {
    StoredResults r;
    r.experiment = testing::tinyExperiment();
    r.points = 6;
    r.samples = 2;
    r.snapshots = 2;
    r.snapshotTimes = {10.0, 10.5};
    const double rho[] = {2, 4, 6, 8, 10, 12};
    for (int k = 0; k < 6; ++k) {
        // V = 8 for rho <= 8: 8, 8, 8, 8; then 8 - 0.5 * 2 = 7 and 8 - 0.5 * 4 = 6.
        const double v = rho[k] <= 8.0 ? 8.0 : 8.0 - 0.5 * (rho[k] - 8.0);
        for (int s = 0; s < 4; ++s) r.bandDensity.push_back(rho[k]), r.bandVelocity.push_back(v);
        r.bandDensityMean.push_back(rho[k]);
        r.bandVelocityMean.push_back(v);
    }
    const VelocityDensityFit vd = fitVelocityDensity(r);
    ASSERT_TRUE(vd.fit.ok);
    EXPECT_EQ(vd.points, 6);
    EXPECT_NEAR(vd.fit.breakpoints[0], 8.0, 1e-6);
    EXPECT_NEAR(vd.fit.slopes[0], 0.0, 1e-9);
    EXPECT_NEAR(vd.fit.slopes[1], -0.5, 1e-9);
    EXPECT_DOUBLE_EQ(vd.densityMin, 2.0);
    EXPECT_DOUBLE_EQ(vd.densityMax, 12.0);
    // Each point's two samples of one 1 s window (two snapshots 0.5 s apart).
    EXPECT_EQ(vd.windows.windows.size(), 12u);
}

// Fewer than four points with band data fit no V(rho): two lines need two
// points each, and a scene pooled with another would fit their difference.
TEST(VelocityDensity, ThreePointsFitNoCriticalDensity) {
    StoredResults r;
    r.experiment = testing::tinyExperiment();
    r.points = 4;
    r.samples = 1;
    r.snapshots = 1;
    r.bandDensity = {5, 10, 15, 0};
    r.bandVelocity = {7, 6, 5, NAN};  // the fourth scene's band stayed empty
    r.bandDensityMean = {5, 10, 15, 0};
    r.bandVelocityMean = {7, 6, 5, NAN};
    const VelocityDensityFit vd = fitVelocityDensity(r);
    EXPECT_EQ(vd.points, 3);
    EXPECT_FALSE(vd.fit.ok);
    EXPECT_EQ(vd.windows.emptySnapshots, 1u);
}

}  // namespace
}  // namespace hopperlab
