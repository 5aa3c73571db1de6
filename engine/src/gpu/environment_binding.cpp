#include "gpu/environment_binding.h"

#include "engine/context.h"
#include "engine/vk_check.h"

namespace engine {

DescriptorSetLayout createEnvironmentSetLayout(VkDevice device) {
    VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                         nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 1;
    info.pBindings = &binding;
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
    return DescriptorSetLayout(device, layout);
}

DescriptorPool allocateSingleSet(VkDevice device, VkDescriptorType type, VkDescriptorSetLayout layout,
                                 VkDescriptorSet& set) {
    VkDescriptorPoolSize size{type, 1};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
    DescriptorPool owned(device, pool);
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = pool;
    allocInfo.descriptorSetCount = 1;
    allocInfo.pSetLayouts = &layout;
    VK_CHECK(vkAllocateDescriptorSets(device, &allocInfo, &set));
    return owned;
}

EnvironmentBinding::EnvironmentBinding(const Context& context, VkDescriptorSetLayout layout) {
    pool_ = allocateSingleSet(context.device(), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, layout, set_);
}

void EnvironmentBinding::bind(VkDevice device, VkImageView cube, VkSampler sampler) {
    VkDescriptorImageInfo imageInfo{sampler, cube, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &imageInfo;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace engine
