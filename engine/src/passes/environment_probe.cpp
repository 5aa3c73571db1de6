#include "reflect/passes/environment_probe.h"

#include <algorithm>
#include <cmath>

#include "passes/environment_atlas.h"
#include "passes/level_targets.h"
#include "reflect/environment/cube_filter.h"
#include "reflect/image/mip_chain.h"
#include "reflect/passes/render_target.h"
#include "reflect/upload/gpu_environment.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"

namespace engine {
namespace {

// Who reads a probe's images between updates: the draws that reflect them,
// the blits of the chain, the prefilter and the sphere or paraboloid map.
constexpr VkPipelineStageFlags2 kCubeReaders =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

}  // namespace

EnvironmentProbe::EnvironmentProbe(const Context& context, uint32_t size, MipFilter filter, float roughest,
                                   EnvironmentMap map, ParaboloidCapture capture)
    : size_(size) {
    const bool warp = map == EnvironmentMap::Paraboloid && capture == ParaboloidCapture::Warp;
    const uint32_t cubeSize = warp ? 1 : size;
    ImageDesc color;
    color.format = kProbeColorFormat;
    color.width = color.height = cubeSize;
    color.mipLevels = uint32_t(mipLayout(cubeSize, cubeSize).size());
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

    uint32_t capturedLevels = 1;
    if (map == EnvironmentMap::Cube)
        while (std::max(1u, cubeSize >> capturedLevels) >= kSmallestCoarseFace) ++capturedLevels;
    faceViews_.resize(capturedLevels);
    for (uint32_t level = 0; level < capturedLevels; ++level)
        for (uint32_t face = 0; face < 6; ++face) {
            VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            info.image = cube_.handle();
            info.viewType = VK_IMAGE_VIEW_TYPE_2D;
            info.format = kProbeColorFormat;
            info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, face, 1};
            faceViews_[level][face] = createImageView(context.device(), info);
        }
    sampler_ = createEnvironmentSampler(context);
    // Shading never reads sharper than roughness 0.03 (surface.glsl's floor),
    // and trilinear filtering reads up to the level above the fractional one.
    constexpr float kShadingRoughnessFloor = 0.03f;
    const float lod = mipLevelFor(std::max(roughest, kShadingRoughnessFloor), size);
    const float levelsRead = std::ceil(std::clamp(lod, 0.0f, float(color.mipLevels - 1)));
    if (warp) {
        atlas_ = std::make_unique<EnvironmentAtlas>(context, size);
    } else {
        if (filter == MipFilter::Ggx && levelsRead >= 1.0f) createPrefilteredCube(context, uint32_t(levelsRead));
        if (map != EnvironmentMap::Cube)
            atlas_ = std::make_unique<EnvironmentAtlas>(context, map, sampled(), sampler_.get());
    }

    // Until its first update the probe is sampled as black, not as garbage.
    OneShotCommands commands(context);
    commands.run([&](VkCommandBuffer cmd) {
        for (const GpuImage* image : {&cube_, &filtered_})
            if (image->handle() != VK_NULL_HANDLE) clearToBlack(cmd, image->handle(), kCubeReaders);
    });
}

EnvironmentProbe::~EnvironmentProbe() = default;

bool EnvironmentProbe::warped() const { return atlas_ && atlas_->drawn(); }

uint64_t EnvironmentProbe::memoryBytes() const {
    const auto bytes = [](const GpuImage& image, uint64_t texelBytes) {
        const ImageDesc& d = image.desc();
        uint64_t texels = 0;
        for (uint32_t level = 0; level < d.mipLevels; ++level)
            texels += uint64_t(std::max(1u, d.width >> level)) * std::max(1u, d.height >> level);
        return texels * (d.cube ? 6 : std::max(1u, d.layers)) * texelBytes;
    };
    constexpr uint64_t kColorTexel = 8;  // kProbeColorFormat
    uint64_t total = bytes(cube_, kColorTexel) + bytes(depth_, 4);
    if (prefiltered()) total += bytes(filtered_, kColorTexel);
    if (atlas_) total += bytes(atlas_->image(), kColorTexel);
    return total;
}

void EnvironmentProbe::createPrefilteredCube(const Context& context, uint32_t filteredLevels) {
    ImageDesc desc = cube_.desc();
    desc.mipLevels = filteredLevels + 1;  // none that nothing reads
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;  // read back by tests
    filtered_ = GpuImage(context, desc);
    filterTargets_ =
        std::make_unique<LevelTargets>(context.device(), cube_, sampler_.get(), filtered_, 1, filteredLevels);
}

uint32_t EnvironmentProbe::filteredLevels() const { return filterTargets_ ? filterTargets_->count() : 0; }

void EnvironmentProbe::beginCapture(VkCommandBuffer cmd, uint32_t faces, uint32_t level) const {
    const uint32_t levels = cube_.desc().mipLevels;
    for (uint32_t face = 0; face < 6; ++face) {
        if ((faces & (1u << face)) == 0) continue;
        // Its old content is redrawn whole: no need to keep it.
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           kCubeReaders, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, face, 1}});
        if (levels > level + 1)
            imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               kCubeReaders, VK_ACCESS_2_NONE,
                               VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               {VK_IMAGE_ASPECT_COLOR_BIT, level + 1, levels - level - 1, face, 1}});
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

void EnvironmentProbe::finishCapture(VkCommandBuffer cmd, uint32_t faces, uint32_t level) const {
    const uint32_t levels = cube_.desc().mipLevels;
    for (uint32_t face = 0; face < 6; ++face) {
        if ((faces & (1u << face)) == 0) continue;
        // The level drawn is read by the blit of the next and, with GGX
        // levels, level 0 by its copy.
        constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT;
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           kReaders, VK_ACCESS_2_TRANSFER_READ_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, face, 1}});
        blitMipChain(cmd, cube_.handle(), size(), levels, face, level);
        if (prefiltered() && level == 0) copyLevel0(cmd, face);
        imageBarrier(cmd, {cube_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           kReaders, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, level, levels - level, face, 1}});
    }
}

void EnvironmentProbe::copyLevel0(VkCommandBuffer cmd, uint32_t face) const {
    const VkImageSubresourceRange level0{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, face, 1};
    imageBarrier(cmd, {filtered_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       kCubeReaders, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT, level0});
    VkImageCopy2 region{VK_STRUCTURE_TYPE_IMAGE_COPY_2};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, face, 1};
    region.extent = {size(), size(), 1};
    VkCopyImageInfo2 copy{VK_STRUCTURE_TYPE_COPY_IMAGE_INFO_2};
    copy.srcImage = cube_.handle();
    copy.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    copy.dstImage = filtered_.handle();
    copy.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    copy.regionCount = 1;
    copy.pRegions = &region;
    vkCmdCopyImage2(cmd, &copy);
    imageBarrier(cmd, {filtered_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, level0});
}

}  // namespace engine
