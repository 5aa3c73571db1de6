#include "passes/level_targets.h"

#include <algorithm>
#include <array>

#include "reflect/vulkan/object_creation.h"
#include "upload/shader_types.h"

namespace engine {

DescriptorSetLayout createLevelPassSetLayout(VkDevice device) {
    std::array<VkDescriptorSetLayoutBinding, 2> bindings{};
    bindings[0] = {uint32_t(gpu::kLevelSourceBinding), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                   VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    bindings[1] = {uint32_t(gpu::kLevelTargetBinding), VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT,
                   nullptr};
    return createDescriptorSetLayout(device, bindings);
}

LevelTargets::LevelTargets(VkDevice device, const GpuImage& source, VkSampler sampler, const GpuImage& target,
                           uint32_t first, uint32_t last)
    : layout_(createLevelPassSetLayout(device)), first_(first) {
    const uint32_t levels = last - first + 1;
    const std::array<VkDescriptorPoolSize, 2> sizes{
        {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, levels}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, levels}}};
    pool_ = createDescriptorPool(device, levels, sizes);
    sets_ = allocateDescriptorSets(device, pool_.get(), std::vector<VkDescriptorSetLayout>(levels, layout_.get()));
    const ImageDesc& desc = target.desc();
    for (uint32_t level = first; level <= last; ++level) {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = target.handle();
        info.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
        info.format = desc.format;
        info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, desc.cube ? 6u : std::max(1u, desc.layers)};
        views_.push_back(createImageView(device, info));
        const VkDescriptorImageInfo sourceInfo{sampler, source.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorImageInfo targetInfo{VK_NULL_HANDLE, views_.back().get(), VK_IMAGE_LAYOUT_GENERAL};
        std::array<VkWriteDescriptorSet, 2> writes{};
        for (VkWriteDescriptorSet& write : writes) {
            write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            write.dstSet = set(level);
            write.descriptorCount = 1;
        }
        writes[0].dstBinding = uint32_t(gpu::kLevelSourceBinding);
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[0].pImageInfo = &sourceInfo;
        writes[1].dstBinding = uint32_t(gpu::kLevelTargetBinding);
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        writes[1].pImageInfo = &targetInfo;
        vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
}

}  // namespace engine
