// The device-memory sub-allocator's bookkeeping: where requests land in a
// block, that alignment is kept, and that freed ranges merge again.

#include <vector>

#include <gtest/gtest.h>

#include "base/range_allocator.h"

namespace {

TEST(RangeAllocator, PlacesRequestsOneAfterAnotherFromTheStart) {
    engine::RangeAllocator block(1024);
    EXPECT_EQ(block.allocate(100, 1), 0u);
    EXPECT_EQ(block.allocate(100, 1), 100u);
    EXPECT_EQ(block.freeBytes(), 824u);
    EXPECT_FALSE(block.empty());
}

TEST(RangeAllocator, AlignsOffsetsAndKeepsThePaddingFree) {
    engine::RangeAllocator block(1024);
    EXPECT_EQ(block.allocate(10, 1), 0u);
    EXPECT_EQ(block.allocate(64, 256), 256u);
    // The bytes between 10 and 256 were skipped, not lost.
    EXPECT_EQ(block.allocate(200, 4), 12u);
    EXPECT_EQ(block.freeBytes(), 1024u - 10 - 64 - 200);
    // Alignments need not be powers of two: 240 is the first multiple of 48
    // in the free range 212..256.
    EXPECT_EQ(block.allocate(8, 48), 240u);
}

TEST(RangeAllocator, RefusesWhatDoesNotFitAnywhere) {
    engine::RangeAllocator block(256);
    EXPECT_EQ(block.allocate(0, 1), std::nullopt);
    EXPECT_EQ(block.allocate(257, 1), std::nullopt);
    EXPECT_EQ(block.allocate(200, 1), 0u);
    // 56 bytes are free, but from offset 200 an alignment of 128 leaves none.
    EXPECT_EQ(block.allocate(40, 128), std::nullopt);
    EXPECT_EQ(block.allocate(56, 8), 200u);
    EXPECT_EQ(block.allocate(1, 1), std::nullopt);
}

TEST(RangeAllocator, FreedRangesAreReusedFirstFit) {
    engine::RangeAllocator block(1024);
    const uint64_t a = *block.allocate(100, 1);
    const uint64_t b = *block.allocate(100, 1);
    ASSERT_TRUE(block.allocate(100, 1));
    block.free(b, 100);
    EXPECT_EQ(block.allocate(50, 1), b);  // the hole, before the free tail
    block.free(a, 100);
    EXPECT_EQ(block.allocate(100, 1), a);
}

TEST(RangeAllocator, FreeingCoalescesWithBothNeighbours) {
    engine::RangeAllocator block(300);
    const uint64_t a = *block.allocate(100, 1);
    const uint64_t b = *block.allocate(100, 1);
    const uint64_t c = *block.allocate(100, 1);
    EXPECT_EQ(block.freeRangeCount(), 0u);
    block.free(a, 100);
    block.free(c, 100);
    EXPECT_EQ(block.freeRangeCount(), 2u);
    block.free(b, 100);  // joins the ranges before and after it
    EXPECT_EQ(block.freeRangeCount(), 1u);
    EXPECT_TRUE(block.empty());
    EXPECT_EQ(block.allocate(300, 1), 0u);  // whole again
}

TEST(RangeAllocator, FreeingInAnyOrderLeavesOneRange) {
    engine::RangeAllocator block(4096);
    std::vector<uint64_t> offsets;
    for (int i = 0; i < 16; ++i) offsets.push_back(*block.allocate(200, 64));
    for (int i : {3, 7, 0, 15, 8, 1, 2, 14, 9, 4, 13, 6, 11, 5, 12, 10}) block.free(offsets[size_t(i)], 200);
    EXPECT_TRUE(block.empty());
    EXPECT_EQ(block.freeRangeCount(), 1u);
}

TEST(RangeAllocator, AlignmentPaddingMergesBackWhenItsNeighbourIsFreed) {
    engine::RangeAllocator block(1024);
    const uint64_t a = *block.allocate(10, 1);
    const uint64_t b = *block.allocate(100, 512);
    EXPECT_EQ(b, 512u);
    EXPECT_EQ(block.freeRangeCount(), 2u);  // the padding 10..512 and the tail
    block.free(b, 100);
    EXPECT_EQ(block.freeRangeCount(), 1u);
    block.free(a, 10);
    EXPECT_TRUE(block.empty());
    EXPECT_EQ(block.allocate(1024, 1024), 0u);
}

}  // namespace
