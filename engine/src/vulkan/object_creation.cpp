#include "reflect/vulkan/object_creation.h"

#include "reflect/vulkan/vk_check.h"

namespace engine {

DescriptorSetLayout createDescriptorSetLayout(VkDevice device, std::span<const VkDescriptorSetLayoutBinding> bindings) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
    return DescriptorSetLayout(device, layout);
}

PipelineLayout createPipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> setLayouts,
                                    std::span<const VkPushConstantRange> pushConstants) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = uint32_t(setLayouts.size());
    info.pSetLayouts = setLayouts.data();
    info.pushConstantRangeCount = uint32_t(pushConstants.size());
    info.pPushConstantRanges = pushConstants.data();
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
    return PipelineLayout(device, layout);
}

DescriptorPool createDescriptorPool(VkDevice device, uint32_t maxSets, std::span<const VkDescriptorPoolSize> sizes,
                                    VkDescriptorPoolCreateFlags flags) {
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = flags;
    info.maxSets = maxSets;
    info.poolSizeCount = uint32_t(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool));
    return DescriptorPool(device, pool);
}

std::vector<VkDescriptorSet> allocateDescriptorSets(VkDevice device, VkDescriptorPool pool,
                                                    std::span<const VkDescriptorSetLayout> layouts) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = uint32_t(layouts.size());
    info.pSetLayouts = layouts.data();
    std::vector<VkDescriptorSet> sets(layouts.size());
    VK_CHECK(vkAllocateDescriptorSets(device, &info, sets.data()));
    return sets;
}

GpuSampler createSampler(VkDevice device, const VkSamplerCreateInfo& info) {
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return GpuSampler(device, sampler);
}

ImageView createImageView(VkDevice device, const VkImageViewCreateInfo& info) {
    VkImageView view;
    VK_CHECK(vkCreateImageView(device, &info, nullptr, &view));
    return ImageView(device, view);
}

CommandPool createCommandPool(VkDevice device, uint32_t queueFamily, VkCommandPoolCreateFlags flags) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.flags = flags;
    info.queueFamilyIndex = queueFamily;
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(device, &info, nullptr, &pool));
    return CommandPool(device, pool);
}

Fence createFence(VkDevice device, bool signalled) {
    VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    info.flags = signalled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
    VkFence fence;
    VK_CHECK(vkCreateFence(device, &info, nullptr, &fence));
    return Fence(device, fence);
}

Semaphore createSemaphore(VkDevice device) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore;
    VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
    return Semaphore(device, semaphore);
}

QueryPool createQueryPool(VkDevice device, VkQueryType type, uint32_t count) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = type;
    info.queryCount = count;
    VkQueryPool pool;
    VK_CHECK(vkCreateQueryPool(device, &info, nullptr, &pool));
    return QueryPool(device, pool);
}

}  // namespace engine
