#pragma once
// GPU timestamps at marks within each frame slot's commands, so that the
// cost of the probe updates and of the main pass can be reported apart.

#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

class GpuTimer {
public:
    GpuTimer(const Context& context, uint32_t slots, uint32_t marksPerSlot);

    // At the start of a slot's commands (outside any rendering).
    void reset(VkCommandBuffer cmd, uint32_t slot);
    // Once every earlier command of the slot has finished.
    void mark(VkCommandBuffer cmd, uint32_t slot, uint32_t mark);
    // Milliseconds from each mark to the next, once the slot's commands have
    // completed; none when timestamps are unsupported or not yet written.
    std::optional<std::vector<double>> intervals(uint32_t slot) const;

private:
    VkDevice device_;
    uint32_t marks_;
    double nanosecondsPerTick_;
    uint64_t validMask_ = 0;
    QueryPool pool_;
    std::vector<bool> written_;
};

}  // namespace engine
