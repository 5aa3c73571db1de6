#include "passes/reference_cube.h"

#include "reflect/passes/environment_probe.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"

namespace engine {

ReferenceCube::ReferenceCube(const Context& context, uint32_t size, VkDescriptorSetLayout environmentLayout,
                             VkSampler sampler)
    : binding_(context, environmentLayout) {
    ImageDesc color;
    color.format = kProbeColorFormat;
    color.width = color.height = size;
    color.cube = true;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    cube_ = GpuImage(context, color);
    for (int face = 0; face < 6; ++face) {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = cube_.handle();
        info.viewType = VK_IMAGE_VIEW_TYPE_2D;
        info.format = kProbeColorFormat;
        info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, uint32_t(face), 1};
        faceViews_[face] = createImageView(context.device(), info);
    }
    binding_.bind(context.device(), cube_, nullptr, sampler);
}

void ReferenceCube::beginCapture(VkCommandBuffer cmd) const {
    imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
}

void ReferenceCube::finishCapture(VkCommandBuffer cmd) const {
    imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

}  // namespace engine
