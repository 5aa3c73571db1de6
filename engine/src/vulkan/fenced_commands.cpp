#include "reflect/vulkan/fenced_commands.h"

#include <cstdint>
#include <utility>
#include <vector>

#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"

namespace engine {
namespace {

std::vector<VkSemaphoreSubmitInfo> submitInfos(std::span<const SemaphoreAtStages> semaphores) {
    std::vector<VkSemaphoreSubmitInfo> infos;
    for (const SemaphoreAtStages& s : semaphores) {
        VkSemaphoreSubmitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        info.semaphore = s.semaphore;
        info.stageMask = s.stages;
        infos.push_back(info);
    }
    return infos;
}

}  // namespace

FencedCommands::FencedCommands(const Context& context)
    : device_(context.device()), queue_(context.queue()),
      pool_(createCommandPool(device_, context.queueFamily(), VK_COMMAND_POOL_CREATE_TRANSIENT_BIT)),
      fence_(createFence(device_, false)) {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool_.get();
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(device_, &info, &commandBuffer_));
}

FencedCommands::~FencedCommands() {
    if (!pending_) return;
    VkFence fence = fence_.get();
    vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
}

FencedCommands::FencedCommands(FencedCommands&& other) noexcept { *this = std::move(other); }

FencedCommands& FencedCommands::operator=(FencedCommands&& other) noexcept {
    if (this != &other) {
        if (pending_) {
            VkFence fence = fence_.get();
            vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
        }
        device_ = other.device_;
        queue_ = other.queue_;
        pool_ = std::move(other.pool_);
        commandBuffer_ = std::exchange(other.commandBuffer_, VK_NULL_HANDLE);
        fence_ = std::move(other.fence_);
        pending_ = std::exchange(other.pending_, false);
    }
    return *this;
}

VkCommandBuffer FencedCommands::begin() {
    wait();
    VK_CHECK(vkResetCommandPool(device_, pool_.get(), 0));
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(commandBuffer_, &info));
    return commandBuffer_;
}

void FencedCommands::submit(std::span<const SemaphoreAtStages> waits, std::span<const SemaphoreAtStages> signals) {
    VK_CHECK(vkEndCommandBuffer(commandBuffer_));
    const std::vector<VkSemaphoreSubmitInfo> waitInfos = submitInfos(waits);
    const std::vector<VkSemaphoreSubmitInfo> signalInfos = submitInfos(signals);
    VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    commandInfo.commandBuffer = commandBuffer_;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.waitSemaphoreInfoCount = uint32_t(waitInfos.size());
    info.pWaitSemaphoreInfos = waitInfos.data();
    info.commandBufferInfoCount = 1;
    info.pCommandBufferInfos = &commandInfo;
    info.signalSemaphoreInfoCount = uint32_t(signalInfos.size());
    info.pSignalSemaphoreInfos = signalInfos.data();
    VK_CHECK(vkQueueSubmit2(queue_, 1, &info, fence_.get()));
    pending_ = true;
}

void FencedCommands::wait() {
    if (!pending_) return;
    VkFence fence = fence_.get();
    VK_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(device_, 1, &fence));
    pending_ = false;
}

}  // namespace engine
