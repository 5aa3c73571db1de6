#pragma once
// Frames recorded while earlier ones still run on the device. Each of the
// slots has its own FencedCommands, used in turn; beginning a slot waits
// only for the frame that last used it. The slot's index says which
// per-frame resources a frame may use: it is what Renderer::record takes as
// frameSlot.

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/passes/renderer.h"
#include "reflect/vulkan/fenced_commands.h"

namespace engine {

class Context;

class FramesInFlight {
public:
    // count: 1 to Renderer::kFramesInFlight (the slots Renderer::record has).
    explicit FramesInFlight(const Context& context, uint32_t count = Renderer::kFramesInFlight);

    uint32_t count() const { return uint32_t(slots_.size()); }
    // The slot the next frame is recorded in.
    uint32_t slot() const { return current_; }
    // Until the frame that last used the slot has finished, so that its
    // results may be read (begin() waits too).
    void wait() { slots_[current_].wait(); }
    // The slot's command buffer, recording.
    VkCommandBuffer begin() { return slots_[current_].begin(); }
    VkCommandBuffer commandBuffer() const { return slots_[current_].commandBuffer(); }
    // Submits the slot's commands and moves on to the next slot.
    void submit(std::span<const SemaphoreAtStages> waits = {}, std::span<const SemaphoreAtStages> signals = {});
    // Until the frame submitted last has finished.
    void waitForLast() { slots_[(current_ + count() - 1) % count()].wait(); }

private:
    std::vector<FencedCommands> slots_;
    uint32_t current_ = 0;
};

}  // namespace engine
