#include "passes/environment_binding.h"

#include <array>

#include "passes/environment_atlas.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "upload/shader_types.h"

namespace engine {

DescriptorSetLayout createEnvironmentSetLayout(VkDevice device) {
    std::array<VkDescriptorSetLayoutBinding, 2> bindings{};
    for (uint32_t binding : {uint32_t(gpu::kEnvironmentBinding), uint32_t(gpu::kEnvironmentAtlasBinding)})
        bindings[binding] = {binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                             nullptr};
    return createDescriptorSetLayout(device, bindings);
}

EnvironmentBinding::EnvironmentBinding(const Context& context, VkDescriptorSetLayout layout) {
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2};
    pool_ = createDescriptorPool(context.device(), 1, {&size, 1});
    set_ = allocateDescriptorSets(context.device(), pool_.get(), {&layout, 1})[0];
}

void EnvironmentBinding::bind(VkDevice device, const GpuImage& cube, const EnvironmentAtlas* atlas, VkSampler sampler) {
    VkImageView atlasView = VK_NULL_HANDLE;
    if (atlas) {
        atlasView = atlas->image().view();
    } else {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = cube.handle();
        info.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
        info.format = cube.desc().format;
        info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, cube.desc().mipLevels, 0, 6};
        cubeFaces_ = createImageView(device, info);
        atlasView = cubeFaces_.get();
    }
    const std::array<VkDescriptorImageInfo, 2> images{{{sampler, cube.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                                       {sampler, atlasView, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}}};
    std::array<VkWriteDescriptorSet, 2> writes{};
    for (uint32_t i = 0; i < 2; ++i) {
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstSet = set_;
        writes[i].dstBinding = i == 0 ? uint32_t(gpu::kEnvironmentBinding) : uint32_t(gpu::kEnvironmentAtlasBinding);
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace engine
