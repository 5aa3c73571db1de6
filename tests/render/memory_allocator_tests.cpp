// Buffers and images take their memory from the context's shared blocks:
// many small ones live in a few allocations at ranges that never overlap,
// keep their bytes apart on the device, and freed ranges and blocks are
// used again; with the validation layer silent throughout.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "reflect/output/readback.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/memory_allocator.h"
#include "reflect/vulkan/resources.h"
#include "test_support.h"
#include "validation.h"

namespace {

constexpr uint32_t kBuffers = 48;
constexpr uint32_t kImages = 24;

VkDeviceSize bufferSize(uint32_t i) { return 700 + 52 * VkDeviceSize(i); }  // sizes that alignment must round
uint8_t patternByte(uint32_t buffer, size_t at) { return uint8_t(buffer * 31 + at * 7); }
uint32_t imageSize(uint32_t i) { return 5 + i % 7; }
uint8_t colourByte(uint32_t image, int channel) { return uint8_t(image * 10 + channel * 50); }

// No two resources that share a VkDeviceMemory overlap in it.
void expectDisjoint(std::vector<engine::MemoryAllocation> ranges) {
    std::sort(ranges.begin(), ranges.end(), [](const engine::MemoryAllocation& a, const engine::MemoryAllocation& b) {
        return std::tie(a.memory, a.offset) < std::tie(b.memory, b.offset);
    });
    for (size_t i = 1; i < ranges.size(); ++i) {
        if (ranges[i].memory != ranges[i - 1].memory) continue;
        EXPECT_GE(ranges[i].offset, ranges[i - 1].offset + ranges[i - 1].size) << "range " << i << " in sorted order";
    }
}

TEST(MemoryAllocator, SmallBuffersAndImagesShareBlocksAndKeepTheirBytesApart) {
    const std::unique_ptr<engine::Context> context = test::makeValidatedContext();
    engine::MemoryAllocator& allocator = context->memoryAllocator();

    std::vector<engine::Buffer> sources, deviceCopies, results;
    std::vector<engine::MemoryAllocation> ranges;
    for (uint32_t i = 0; i < kBuffers; ++i) {
        const VkDeviceSize size = bufferSize(i);
        sources.emplace_back(*context, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        deviceCopies.emplace_back(*context, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  false);
        results.emplace_back(*context, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        for (const engine::Buffer* b : {&sources.back(), &deviceCopies.back(), &results.back()})
            ranges.push_back(b->memory());
    }
    // Every source is written before any is checked: a mapping that
    // overlapped another would show in the other's bytes.
    for (uint32_t i = 0; i < kBuffers; ++i) {
        auto* bytes = static_cast<uint8_t*>(sources[i].mapped());
        for (size_t at = 0; at < bufferSize(i); ++at) bytes[at] = patternByte(i, at);
    }

    std::vector<engine::GpuImage> images;
    std::vector<engine::Readback> readbacks;
    for (uint32_t i = 0; i < kImages; ++i) {
        engine::ImageDesc desc;
        desc.width = desc.height = imageSize(i);
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        images.emplace_back(*context, desc);
        ranges.push_back(images.back().memory());
        readbacks.emplace_back(*context, desc.width, desc.height);
    }

    const engine::MemoryUse use = allocator.use();
    EXPECT_EQ(use.dedicated, 0u);
    // Buffers in one block per memory type they use, images in another.
    EXPECT_LE(use.blocks, 3u) << "for " << 3 * kBuffers + 2 * kImages << " resources";
    EXPECT_EQ(sources.front().memory().memory, sources.back().memory().memory);
    EXPECT_EQ(images.front().memory().memory, images.back().memory().memory);
    EXPECT_NE(images.front().memory().memory, sources.front().memory().memory);
    expectDisjoint(ranges);

    engine::OneShotCommands commands(*context);
    commands.run([&](VkCommandBuffer cmd) {
        for (uint32_t i = 0; i < kBuffers; ++i) {
            const VkBufferCopy all{0, 0, bufferSize(i)};
            vkCmdCopyBuffer(cmd, sources[i].handle(), deviceCopies[i].handle(), 1, &all);
        }
        engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        for (uint32_t i = 0; i < kBuffers; ++i) {
            const VkBufferCopy all{0, 0, bufferSize(i)};
            vkCmdCopyBuffer(cmd, deviceCopies[i].handle(), results[i].handle(), 1, &all);
            engine::copiedToHostBarrier(cmd, results[i].handle());
        }

        for (uint32_t i = 0; i < kImages; ++i) {
            const VkImage image = images[i].handle();
            engine::imageBarrier(cmd, {image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                       VK_ACCESS_2_TRANSFER_WRITE_BIT});
            VkClearColorValue colour{};
            for (int c = 0; c < 4; ++c) colour.float32[c] = float(colourByte(i, c)) / 255.0f;
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
            engine::imageBarrier(cmd, {image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                       VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
        }
        // Every image is cleared before any is read back.
        for (uint32_t i = 0; i < kImages; ++i) readbacks[i].record(cmd, images[i].handle());
    });

    for (uint32_t i = 0; i < kBuffers; ++i) {
        const auto* bytes = static_cast<const uint8_t*>(results[i].mapped());
        size_t wrong = 0;
        for (size_t at = 0; at < bufferSize(i); ++at) wrong += bytes[at] != patternByte(i, at);
        EXPECT_EQ(wrong, 0u) << "buffer " << i;
    }
    for (uint32_t i = 0; i < kImages; ++i) {
        const engine::Pixels pixels = readbacks[i].pixels();
        size_t wrong = 0;
        for (size_t at = 0; at < pixels.rgba.size(); ++at) wrong += pixels.rgba[at] != colourByte(i, int(at % 4));
        EXPECT_EQ(wrong, 0u) << "image " << i;
    }
    EXPECT_EQ(context->validationMessageCount(), 0u);
}

TEST(MemoryAllocator, FreedRangesAndBlocksAreUsedAgain) {
    const std::unique_ptr<engine::Context> context = test::makeValidatedContext();
    engine::MemoryAllocator& allocator = context->memoryAllocator();
    auto makeBuffers = [&] {
        std::vector<engine::Buffer> buffers;
        for (uint32_t i = 0; i < kBuffers; ++i)
            buffers.emplace_back(*context, bufferSize(i), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        return buffers;
    };

    std::vector<engine::Buffer> buffers = makeBuffers();
    const engine::MemoryUse full = allocator.use();
    EXPECT_GT(full.usedBytes, 0u);

    // A range in the middle, freed, takes the next request that fits.
    const engine::MemoryAllocation middle = buffers[kBuffers / 2].memory();
    buffers[kBuffers / 2] = engine::Buffer();
    const engine::Buffer again(*context, bufferSize(kBuffers / 2), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    EXPECT_EQ(again.memory().memory, middle.memory);
    EXPECT_EQ(again.memory().offset, middle.offset);
    EXPECT_EQ(again.mapped(), middle.mapped);

    // All freed: the block stays as a spare, and the same buffers fit into it
    // again without a new allocation.
    buffers.clear();
    EXPECT_EQ(allocator.use().usedBytes, again.memory().size);
    buffers = makeBuffers();
    EXPECT_EQ(allocator.use().blocks, full.blocks);
    EXPECT_EQ(allocator.use().blockBytes, full.blockBytes);
    EXPECT_EQ(context->validationMessageCount(), 0u);
}

TEST(MemoryAllocator, EmptiedBlocksAreReleasedButOneSpare) {
    const std::unique_ptr<engine::Context> context = test::makeValidatedContext();
    engine::MemoryAllocator& allocator = context->memoryAllocator();
    // Three MiB each, small enough to share: eight are more than the first
    // block holds, so that the pool grows to several blocks.
    constexpr VkDeviceSize kSize = VkDeviceSize(3) << 20;
    std::vector<engine::Buffer> buffers;
    for (int i = 0; i < 8; ++i) buffers.emplace_back(*context, kSize, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    EXPECT_GE(allocator.use().blocks, 2u);
    EXPECT_EQ(allocator.use().dedicated, 0u);
    buffers.clear();
    const engine::MemoryUse empty = allocator.use();
    EXPECT_EQ(empty.blocks, 1u);
    EXPECT_EQ(empty.usedBytes, 0u);
    EXPECT_EQ(context->validationMessageCount(), 0u);
}

TEST(MemoryAllocator, ResourcesTooLargeToShareABlockGetTheirOwnMemory) {
    const std::unique_ptr<engine::Context> context = test::makeValidatedContext();
    engine::MemoryAllocator& allocator = context->memoryAllocator();
    {
        const engine::Buffer large(*context, engine::MemoryAllocator::kDedicatedAbove + 1,
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        EXPECT_EQ(allocator.use().dedicated, 1u);
        EXPECT_EQ(allocator.use().blocks, 0u);
        EXPECT_EQ(large.memory().offset, 0u);
        ASSERT_NE(large.mapped(), nullptr);
        static_cast<uint8_t*>(large.mapped())[engine::MemoryAllocator::kDedicatedAbove] = 1;  // the last byte
    }
    EXPECT_EQ(allocator.use().dedicated, 0u);
    EXPECT_EQ(context->validationMessageCount(), 0u);
}

// A staging buffer's memory goes back with it, however small: in a shared
// block it would keep the block, and on lavapipe its touched pages.
TEST(MemoryAllocator, TransientBuffersGetTheirOwnMemoryEvenWhenSmall) {
    const std::unique_ptr<engine::Context> context = test::makeValidatedContext();
    engine::MemoryAllocator& allocator = context->memoryAllocator();
    const uint32_t blocksBefore = allocator.use().blocks;
    {
        const engine::Buffer staging(*context, 4096, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true,
                                     engine::BufferLifetime::Transient);
        EXPECT_EQ(allocator.use().dedicated, 1u);
        EXPECT_EQ(allocator.use().blocks, blocksBefore);
        EXPECT_EQ(staging.memory().block, nullptr);
        ASSERT_NE(staging.mapped(), nullptr);
        static_cast<uint8_t*>(staging.mapped())[4095] = 1;
    }
    EXPECT_EQ(allocator.use().dedicated, 0u);
    EXPECT_EQ(allocator.use().blocks, blocksBefore);
    EXPECT_EQ(context->validationMessageCount(), 0u);
}

}  // namespace
