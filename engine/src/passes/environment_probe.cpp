#include "reflect/passes/environment_probe.h"

#include <algorithm>

#include "reflect/image/mip_chain.h"
#include "reflect/passes/render_target.h"
#include "reflect/upload/gpu_environment.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"

namespace engine {

EnvironmentProbe::EnvironmentProbe(const Context& context, uint32_t size) {
    ImageDesc color;
    color.format = kProbeColorFormat;
    color.width = color.height = size;
    color.mipLevels = uint32_t(mipLayout(size, size).size());
    color.cube = true;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                  VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    cube_ = GpuImage(context, color);

    ImageDesc depth;
    depth.format = kDepthFormat;
    depth.width = depth.height = size;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    depth_ = GpuImage(context, depth);

    for (int face = 0; face < 6; ++face) {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = cube_.handle();
        info.viewType = VK_IMAGE_VIEW_TYPE_2D;
        info.format = kProbeColorFormat;
        info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, uint32_t(face), 1};
        faceViews_[face] = createImageView(context.device(), info);
    }
    sampler_ = createEnvironmentSampler(context);

    // Until its first update the probe is sampled as black, not as garbage.
    OneShotCommands commands(context);
    commands.run([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT});
        VkClearColorValue black{};
        VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
        vkCmdClearColorImage(cmd, cube_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &all);
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    });
}

void EnvironmentProbe::beginCapture(VkCommandBuffer cmd, uint32_t faces) const {
    const uint32_t levels = cube_.desc().mipLevels;
    for (uint32_t face = 0; face < 6; ++face) {
        if ((faces & (1u << face)) == 0) continue;
        // Its old content is redrawn whole: no need to keep it.
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, face, 1}});
        if (levels > 1)
            imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE,
                               VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               {VK_IMAGE_ASPECT_COLOR_BIT, 1, levels - 1, face, 1}});
    }
}

void EnvironmentProbe::beginFace(VkCommandBuffer cmd) const {
    imageBarrier(cmd, {depth_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                       {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1}});
}

void EnvironmentProbe::finishCapture(VkCommandBuffer cmd, uint32_t faces) const {
    const uint32_t levels = cube_.desc().mipLevels;
    for (uint32_t face = 0; face < 6; ++face) {
        if ((faces & (1u << face)) == 0) continue;
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, face, 1}});
        int32_t size = int32_t(this->size());
        for (uint32_t level = 1; level < levels; ++level) {
            const int32_t half = std::max(1, size / 2);
            VkImageBlit2 region{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, face, 1};
            region.srcOffsets[1] = {size, size, 1};
            region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, face, 1};
            region.dstOffsets[1] = {half, half, 1};
            VkBlitImageInfo2 blit{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
            blit.srcImage = blit.dstImage = cube_.handle();
            blit.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            blit.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
            blit.regionCount = 1;
            blit.pRegions = &region;
            blit.filter = VK_FILTER_LINEAR;
            vkCmdBlitImage2(cmd, &blit);
            imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                               VK_ACCESS_2_TRANSFER_READ_BIT, {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, face, 1}});
            size = half;
        }
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, face, 1}});
    }
}

}  // namespace engine
