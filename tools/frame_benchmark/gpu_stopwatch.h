#pragma once
// GPU timestamps at marks within one command buffer, read once it has
// completed: how the benchmark times the renderer's frame as a whole, the
// readback and the reference passes, all the same way.

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {
class Context;
}  // namespace engine

class GpuStopwatch {
public:
    // Throws engine::Error where the device's queue has no timestamps.
    GpuStopwatch(const engine::Context& context, uint32_t marks);

    // Before the first mark of a command buffer (outside any rendering).
    void reset(VkCommandBuffer cmd) const;
    // Once every earlier command has finished.
    void mark(VkCommandBuffer cmd, uint32_t mark) const;
    // Milliseconds from each mark to the next, after the commands completed.
    std::vector<double> intervalsMs() const;

private:
    VkDevice device_;
    uint32_t marks_;
    double nanosecondsPerTick_;
    uint64_t validMask_;
    engine::QueryPool pool_;
};
