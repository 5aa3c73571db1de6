#include "passes/environment_binding.h"

#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "upload/shader_types.h"

namespace engine {

DescriptorSetLayout createEnvironmentSetLayout(VkDevice device) {
    const VkDescriptorSetLayoutBinding binding{gpu::kEnvironmentBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    return createDescriptorSetLayout(device, {&binding, 1});
}

EnvironmentBinding::EnvironmentBinding(const Context& context, VkDescriptorSetLayout layout) {
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    pool_ = createDescriptorPool(context.device(), 1, {&size, 1});
    set_ = allocateDescriptorSets(context.device(), pool_.get(), {&layout, 1})[0];
}

void EnvironmentBinding::bind(VkDevice device, VkImageView cube, VkSampler sampler) {
    VkDescriptorImageInfo imageInfo{sampler, cube, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = gpu::kEnvironmentBinding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &imageInfo;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace engine
