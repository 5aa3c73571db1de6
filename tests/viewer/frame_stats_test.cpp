// Frame statistics: medians and the graph's order, in fixed storage.

#include <gtest/gtest.h>

#include "frame_stats.h"

namespace {

TEST(FrameStats, MedianOfOddAndEvenCounts) {
    viewer::FrameStats stats;
    EXPECT_EQ(stats.median(), 0.0);
    for (double ms : {5.0, 1.0, 3.0}) stats.add(ms);
    EXPECT_EQ(stats.median(), 3.0);
    stats.add(10.0);
    EXPECT_EQ(stats.median(), 4.0);  // (3 + 5) / 2
    EXPECT_EQ(stats.last(), 10.0);
    EXPECT_EQ(stats.count(), 4u);
}

TEST(FrameStats, GraphHoldsTheLatestFramesOldestFirst) {
    viewer::FrameStats stats;
    const size_t n = viewer::FrameStats::kGraphFrames + 10;
    for (size_t i = 0; i < n; ++i) stats.add(double(i));
    const std::vector<float>& graph = stats.graph();
    ASSERT_EQ(graph.size(), viewer::FrameStats::kGraphFrames);
    EXPECT_EQ(graph.front(), 10.0f);
    EXPECT_EQ(graph.back(), float(n - 1));
}

TEST(FrameStats, MedianForgetsFramesBeyondItsWindow) {
    viewer::FrameStats stats;
    for (size_t i = 0; i < viewer::FrameStats::kMedianFrames; ++i) stats.add(100.0);
    for (size_t i = 0; i < viewer::FrameStats::kMedianFrames; ++i) stats.add(1.0);
    EXPECT_EQ(stats.median(), 1.0);
}

TEST(FrameStats, ResidentMemoryIsReadable) {
    EXPECT_GT(viewer::residentMemoryBytes(), 1u << 20);
}

}  // namespace
