#pragma once
// Command recording helpers: one-shot submission and image barriers that
// name their real stages and accesses (synchronization2).

#include <functional>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/fenced_commands.h"

namespace engine {

class Context;

// Records commands with `record`, submits them and waits for completion;
// or, split in two, submits and lets the caller wait later, so that the CPU
// can prepare the next batch meanwhile. Destruction waits for a pending
// submission.
class OneShotCommands {
public:
    explicit OneShotCommands(const Context& context) : commands_(context) {}
    void run(const std::function<void(VkCommandBuffer)>& record);
    void submit(const std::function<void(VkCommandBuffer)>& record);
    void wait() { commands_.wait(); }  // for the last submit(); returns at once when none is pending

private:
    FencedCommands commands_;
};

struct ImageBarrier {
    VkImage image = VK_NULL_HANDLE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0,
                                  VK_REMAINING_ARRAY_LAYERS};
};

void imageBarrier(VkCommandBuffer cmd, const ImageBarrier& barrier);

// Every level and layer of a new colour image cleared to black and left in
// SHADER_READ_ONLY_OPTIMAL for shaders of `readers`: sampled as black, not as
// garbage, before anything is drawn into it.
void clearToBlack(VkCommandBuffer cmd, VkImage image, VkPipelineStageFlags2 readers);

// Levels first + 1 to levels - 1 of `layer` of a square image of side
// `size` (at level 0), each blitted from the one above (a box filter): level
// `first` must be in TRANSFER_SRC_OPTIMAL and the ones below it in
// TRANSFER_DST_OPTIMAL; all of them are left in TRANSFER_SRC_OPTIMAL, the
// last blit's writes visible to blits.
void blitMipChain(VkCommandBuffer cmd, VkImage image, uint32_t size, uint32_t levels, uint32_t layer,
                  uint32_t first = 0);

// Copies into `buffer` become visible to the host once the submission completes.
void copiedToHostBarrier(VkCommandBuffer cmd, VkBuffer buffer);

// Every earlier `srcAccess` in `srcStage` is made visible to later `dstAccess`
// in `dstStage`, for all resources.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace engine
