#include "gpu_stopwatch.h"

#include "reflect/base/error.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"

GpuStopwatch::GpuStopwatch(const engine::Context& context, uint32_t marks)
    : device_(context.device()), marks_(marks), nanosecondsPerTick_(context.properties().limits.timestampPeriod) {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &familyCount, families.data());
    const uint32_t validBits = families[context.queueFamily()].timestampValidBits;
    if (validBits == 0) throw engine::Error("the device has no GPU timestamps, which the benchmark needs");
    validMask_ = validBits >= 64 ? ~uint64_t(0) : (uint64_t(1) << validBits) - 1;
    pool_ = engine::createQueryPool(device_, VK_QUERY_TYPE_TIMESTAMP, marks);
}

void GpuStopwatch::reset(VkCommandBuffer cmd) const { vkCmdResetQueryPool(cmd, pool_.get(), 0, marks_); }

void GpuStopwatch::mark(VkCommandBuffer cmd, uint32_t mark) const {
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), mark);
}

std::vector<double> GpuStopwatch::intervalsMs() const {
    std::vector<uint64_t> ticks(marks_);
    VK_CHECK(vkGetQueryPoolResults(device_, pool_.get(), 0, marks_, ticks.size() * sizeof(uint64_t), ticks.data(),
                                   sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    std::vector<double> ms;
    for (uint32_t i = 0; i + 1 < marks_; ++i)
        ms.push_back(double((ticks[i + 1] - ticks[i]) & validMask_) * nanosecondsPerTick_ * 1e-6);
    return ms;
}
