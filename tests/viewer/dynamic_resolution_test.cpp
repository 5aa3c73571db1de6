// The viewer's frame-rate controller: the scale it picks while things move,
// full resolution soon after they stop, and the probe faces it fits in the
// frame's budget.

#include <gtest/gtest.h>

#include "dynamic_resolution.h"

using viewer::DynamicResolution;

namespace {

// Frames at `ms` each, moving, from `start` seconds; returns the clock after them.
double run(DynamicResolution& d, int frames, double ms, bool moving, double start) {
    double now = start;
    for (int i = 0; i < frames; ++i) {
        now += ms / 1000.0;
        d.update(ms, moving, now);
    }
    return now;
}

}  // namespace

TEST(DynamicResolution, OffIsAlwaysFullResolution) {
    DynamicResolution d(0.0);
    run(d, 10, 500.0, true, 0.0);
    EXPECT_EQ(d.scale(), 1.0f);
    EXPECT_FALSE(d.enabled());
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 100.0), 4u);
}

TEST(DynamicResolution, ASlowMovingFrameGoesDownInSixteenthsToTheFloor) {
    DynamicResolution d(30.0);
    d.update(40.0, true, 0.0);
    const float first = d.scale();
    EXPECT_LT(first, 1.0f);
    EXPECT_GE(first, DynamicResolution::kFloor);
    EXPECT_EQ(first * 16.0f, float(int(first * 16.0f)));
    run(d, 30, 500.0, true, 0.0);
    EXPECT_EQ(d.scale(), DynamicResolution::kFloor);
}

TEST(DynamicResolution, AFrameWithinBudgetClimbsBackToFull) {
    DynamicResolution d(30.0);
    double now = run(d, 30, 500.0, true, 0.0);
    ASSERT_EQ(d.scale(), DynamicResolution::kFloor);
    run(d, 30, 10.0, true, now);
    EXPECT_EQ(d.scale(), 1.0f);
}

TEST(DynamicResolution, FullResolutionAQuarterSecondAfterEverythingStops) {
    DynamicResolution d(30.0);
    double now = run(d, 30, 200.0, true, 0.0);
    ASSERT_LT(d.scale(), 1.0f);
    d.update(200.0, false, now + 0.1);
    EXPECT_LT(d.scale(), 1.0f);  // still within the moment
    d.update(200.0, false, now + DynamicResolution::kStillSeconds);
    EXPECT_EQ(d.scale(), 1.0f);
    // A still start draws at full resolution from the first frame.
    DynamicResolution still(30.0);
    still.update(500.0, false, 10.0);
    EXPECT_EQ(still.scale(), 1.0f);
}

TEST(DynamicResolution, ProbeFacesFitWhatTheFrameLeaves) {
    DynamicResolution d(25.0);  // a 40 ms budget
    d.update(50.0, true, 1.0);
    // 10 ms a face; 20 ms of other work leaves room for 2.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 20.0), 2u);
    // Never none: probes always catch up.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 39.0), 1u);
    // Other work alone over budget: fewer faces would not make the frame fit.
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 45.0), 4u);
    // No cap: at most every face.
    DynamicResolution fast(25.0);
    fast.update(50.0, true, 1.0);
    EXPECT_EQ(fast.probeFaces(0, 12, 12, 12.0, 0.0), 12u);
    // Still: the cap.
    d.update(50.0, false, 2.0);
    EXPECT_EQ(d.probeFaces(4, 12, 4, 40.0, 20.0), 4u);
}
