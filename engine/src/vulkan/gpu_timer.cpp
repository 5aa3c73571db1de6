#include "vulkan/gpu_timer.h"

#include <vector>

#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"

namespace engine {

GpuTimer::GpuTimer(const Context& context, uint32_t slots, uint32_t marksPerSlot)
    : device_(context.device()), marks_(marksPerSlot),
      nanosecondsPerTick_(context.properties().limits.timestampPeriod), written_(slots, false) {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &familyCount, families.data());
    const uint32_t validBits = families[context.queueFamily()].timestampValidBits;
    if (validBits == 0) return;
    validMask_ = validBits >= 64 ? ~uint64_t(0) : (uint64_t(1) << validBits) - 1;

    pool_ = createQueryPool(device_, VK_QUERY_TYPE_TIMESTAMP, slots * marksPerSlot);
}

void GpuTimer::reset(VkCommandBuffer cmd, uint32_t slot) {
    if (!pool_.get()) return;
    vkCmdResetQueryPool(cmd, pool_.get(), slot * marks_, marks_);
    written_[slot] = true;
}

void GpuTimer::mark(VkCommandBuffer cmd, uint32_t slot, uint32_t mark) {
    if (!pool_.get()) return;
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), slot * marks_ + mark);
}

std::optional<std::vector<double>> GpuTimer::intervals(uint32_t slot) const {
    if (!pool_.get() || !written_[slot]) return std::nullopt;
    std::vector<uint64_t> ticks(marks_);
    const VkResult result = vkGetQueryPoolResults(device_, pool_.get(), slot * marks_, marks_,
                                                  ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                                  VK_QUERY_RESULT_64_BIT);
    if (result == VK_NOT_READY) return std::nullopt;
    VK_CHECK(result);
    std::vector<double> ms;
    for (uint32_t i = 0; i + 1 < marks_; ++i)
        ms.push_back(double((ticks[i + 1] - ticks[i]) & validMask_) * nanosecondsPerTick_ * 1e-6);
    return ms;
}

}  // namespace engine
