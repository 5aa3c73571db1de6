#pragma once
// One call per Vulkan object: each makes the object and returns its owner,
// or throws engine::Error (VK_CHECK) naming the call that failed.

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

DescriptorSetLayout createDescriptorSetLayout(VkDevice device, std::span<const VkDescriptorSetLayoutBinding> bindings);
PipelineLayout createPipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> setLayouts,
                                    std::span<const VkPushConstantRange> pushConstants);
DescriptorPool createDescriptorPool(VkDevice device, uint32_t maxSets, std::span<const VkDescriptorPoolSize> sizes,
                                    VkDescriptorPoolCreateFlags flags = 0);
// One set per layout, from `pool`; they live as long as the pool.
std::vector<VkDescriptorSet> allocateDescriptorSets(VkDevice device, VkDescriptorPool pool,
                                                    std::span<const VkDescriptorSetLayout> layouts);
GpuSampler createSampler(VkDevice device, const VkSamplerCreateInfo& info);
ImageView createImageView(VkDevice device, const VkImageViewCreateInfo& info);
CommandPool createCommandPool(VkDevice device, uint32_t queueFamily, VkCommandPoolCreateFlags flags);
Fence createFence(VkDevice device, bool signalled);
Semaphore createSemaphore(VkDevice device);
QueryPool createQueryPool(VkDevice device, VkQueryType type, uint32_t count);

}  // namespace engine
