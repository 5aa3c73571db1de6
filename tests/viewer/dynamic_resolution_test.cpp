// The viewer's frame-rate controller: the scale it picks while things move,
// full resolution soon after they stop, and the probe faces it fits in the
// frame's budget.

#include <cmath>
#include <deque>

#include <gtest/gtest.h>

#include "dynamic_resolution.h"

using viewer::DynamicResolution;

namespace {

// A GPU whose frame costs `fullMs` at full resolution and the square of the
// scale of that, measured `lag` frames late (frames in flight). Runs
// `frames` moving frames from `start` seconds, 50 ms apart; returns the
// scales picked.
std::vector<float> run(DynamicResolution& d, int frames, double fullMs, int lag = 0, double start = 0.0) {
    std::deque<float> drawn(size_t(lag) + 1, 1.0f);
    std::vector<float> scales;
    for (int i = 0; i < frames; ++i) {
        const float measured = drawn.front();
        drawn.pop_front();
        d.update(true, start + 0.05 * i, fullMs * measured * measured, measured);
        drawn.push_back(d.scale());
        scales.push_back(d.scale());
    }
    return scales;
}

}  // namespace

TEST(DynamicResolution, OffIsAlwaysFullResolution) {
    DynamicResolution d(0.0);
    run(d, 10, 500.0);
    EXPECT_EQ(d.scale(), 1.0f);
    EXPECT_FALSE(d.enabled());
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 100.0, 0), 4u);
}

TEST(DynamicResolution, ASlowMovingFrameGoesDownInSixteenthsToTheFloor) {
    DynamicResolution d(30.0);
    d.update(true, 0.0, 40.0, 1.0f);
    const float first = d.scale();
    EXPECT_LT(first, 1.0f);
    EXPECT_GE(first, DynamicResolution::kFloor);
    EXPECT_EQ(first * 16.0f, std::round(first * 16.0f));
    run(d, 30, 500.0);
    EXPECT_EQ(d.scale(), DynamicResolution::kFloor);
}

TEST(DynamicResolution, LateMeasurementsSettleWithoutSwinging) {
    // 45 ms at full resolution against a 33.3 ms budget, aiming at 30 ms:
    // 13/16 fits (29.7 ms), 14/16 would not (34.5 ms, over the budget
    // itself). Measured two frames late, the scale settles there and stays.
    for (int lag : {0, 1, 2}) {
        DynamicResolution d(30.0);
        const std::vector<float> scales = run(d, 60, 45.0, lag);
        for (size_t i = 40; i < scales.size(); ++i) EXPECT_EQ(scales[i], scales.back()) << "lag " << lag << ", frame " << i;
        EXPECT_EQ(scales.back(), 13.0f / 16.0f) << "lag " << lag;
    }
}

TEST(DynamicResolution, AMovingStartDrawsAtTheFloorUntilAFrameIsMeasured) {
    DynamicResolution d(30.0);
    d.update(true, 0.0, 0.0, 1.0f);
    EXPECT_EQ(d.scale(), DynamicResolution::kFloor);
    EXPECT_EQ(d.probeCaptureLevel(), 2u);
    // Measured, it climbs as far as the aim allows: 10 ms at the floor
    // would be 100 ms at full size, and 30 ms fits at about 9/16.
    run(d, 40, 100.0, 0, 1.0);
    EXPECT_GE(d.scale(), 8.0f / 16.0f);
    EXPECT_LE(d.scale(), 9.0f / 16.0f);
    // Once measured, a frame without a measurement keeps the scale it has.
    const float scale = d.scale();
    d.update(true, 5.0, 0.0, 1.0f);
    EXPECT_EQ(d.scale(), scale);
}

TEST(DynamicResolution, AFrameWithinBudgetClimbsBackToFull) {
    DynamicResolution d(30.0);
    run(d, 30, 500.0);
    ASSERT_EQ(d.scale(), DynamicResolution::kFloor);
    run(d, 30, 10.0, 0, 2.0);
    EXPECT_EQ(d.scale(), 1.0f);
}

TEST(DynamicResolution, FullResolutionAQuarterSecondAfterEverythingStops) {
    DynamicResolution d(30.0);
    run(d, 30, 200.0);
    ASSERT_LT(d.scale(), 1.0f);
    const double lastMotion = 0.05 * 29;
    d.update(false, lastMotion + 0.1, 200.0, d.scale());
    EXPECT_LT(d.scale(), 1.0f);  // still within the moment
    d.update(false, lastMotion + DynamicResolution::kStillSeconds, 200.0, d.scale());
    EXPECT_EQ(d.scale(), 1.0f);
    // A still start draws at full resolution from the first frame, and a
    // reset (FXAA turned off) goes back to it at once.
    DynamicResolution still(30.0);
    still.update(false, 10.0, 500.0, 1.0f);
    EXPECT_EQ(still.scale(), 1.0f);
    run(d, 10, 500.0, 0, 5.0);
    d.reset();
    EXPECT_EQ(d.scale(), 1.0f);
}

TEST(DynamicResolution, ProbeFacesAreCutOnlyAtTheFloorAndToWhatFits) {
    DynamicResolution d(25.0);  // a 40 ms budget: aiming at 36 ms
    d.update(true, 1.0, 42.0, 1.0f);
    ASSERT_GT(d.scale(), DynamicResolution::kFloor);
    // Above the floor, resolution is the lever: the cap.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 20.0, 0), 4u);
    run(d, 30, 1000.0, 0, 2.0);
    ASSERT_EQ(d.scale(), DynamicResolution::kFloor);
    // 10 ms a face; 16 ms of other work leaves room for 2, 17 ms for 1.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 16.0, 0), 2u);
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 17.0, 0), 1u);
    // Never none: probes always catch up.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 35.0, 0), 1u);
    // Never so few that a face would wait more than two frames: 7 out of
    // date need 4 a frame, 5 need 3 (where 2 would fit); the cap still
    // holds: 9 would need 5.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 16.0, 7), 4u);
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 16.0, 5), 3u);
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 35.0, 3), 2u);
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 35.0, 9), 4u);
    // Other work alone over the aim: fewer faces would not make the frame fit.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 37.0, 0), 4u);
    // Still: the cap.
    d.update(false, 10.0, 100.0, 0.5f);
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 20.0, 0), 4u);
    // No cap: at most every face.
    DynamicResolution fast(25.0);
    run(fast, 30, 1000.0);
    EXPECT_EQ(fast.probeFaces(0, 12, 12, 12.0, 0.0, 0), 12u);
}

TEST(DynamicResolution, ProbesCaptureAsMuchSmallerAsTheMainPassAndGetFinerOnlyWellPastRounding) {
    DynamicResolution d(30.0);
    EXPECT_EQ(d.probeCaptureLevel(), 0u);
    run(d, 30, 500.0);
    ASSERT_EQ(d.scale(), DynamicResolution::kFloor);
    EXPECT_EQ(d.probeCaptureLevel(), 2u);  // 16/5 is 2^1.68
    // A GPU that fits the aim at about 3/4 (30 ms = 53 ms * 0.75^2):
    // 12/16 rounds to full size (2^0.42), but coming from below the level
    // stays at a half until 14/16.
    run(d, 40, 53.0, 0, 2.0);
    ASSERT_EQ(d.scale(), 12.0f / 16.0f);
    EXPECT_EQ(d.probeCaptureLevel(), 1u);
    run(d, 40, 36.0, 0, 4.0);
    ASSERT_GE(d.scale(), 14.0f / 16.0f);
    EXPECT_EQ(d.probeCaptureLevel(), 0u);
    // Going down, coarser at once: 11/16 is 2^0.54.
    run(d, 40, 80.0, 0, 6.0);
    ASSERT_LE(d.scale(), 11.0f / 16.0f);
    ASSERT_GE(d.scale(), 6.0f / 16.0f);
    EXPECT_EQ(d.probeCaptureLevel(), 1u);
    // Still: full size.
    d.update(false, 100.0, 70.0, d.scale());
    EXPECT_EQ(d.probeCaptureLevel(), 0u);
}
