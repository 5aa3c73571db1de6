#pragma once
// A command pool, its one primary command buffer and the fence its
// submissions signal: what a batch of work needs to be recorded again once
// the device has finished the last one. OneShotCommands and FramesInFlight
// are made of it.

#include <span>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

// A binary semaphore a submission waits on or signals, and the stages it
// orders (synchronization2's stage masks).
struct SemaphoreAtStages {
    VkSemaphore semaphore = VK_NULL_HANDLE;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
};

class FencedCommands {
public:
    explicit FencedCommands(const Context& context);
    // Waits for a pending submission, so that unwinding after an error never
    // frees what the device still uses.
    ~FencedCommands();
    FencedCommands(FencedCommands&& other) noexcept;
    FencedCommands& operator=(FencedCommands&& other) noexcept;

    // Waits for the last submission, resets the pool and begins recording
    // (for one submission) into the command buffer it returns.
    VkCommandBuffer begin();
    // Ends recording and submits to the context's queue; the fence signals
    // when the device has finished.
    void submit(std::span<const SemaphoreAtStages> waits = {}, std::span<const SemaphoreAtStages> signals = {});
    // For the last submission; returns at once when none is pending.
    void wait();

    VkCommandBuffer commandBuffer() const { return commandBuffer_; }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    CommandPool pool_;
    VkCommandBuffer commandBuffer_ = VK_NULL_HANDLE;  // lives as long as the pool
    Fence fence_;                                     // unsignalled whenever nothing is pending
    bool pending_ = false;
};

}  // namespace engine
