#include "passes/environment_atlas.h"

#include <algorithm>
#include <cmath>

#include "reflect/image/mip_chain.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "upload/shader_types.h"

#include "spirv/environment_resample_comp.h"

namespace engine {
namespace {

uint32_t layers(EnvironmentMap kind) { return kind == EnvironmentMap::Paraboloid ? 2 : 1; }

// A sphere map spends its texels unevenly: at twice the cube's size its
// centre is as sharp as a cube face's and its rim far less. A paraboloid at
// the cube's size is 0.8 as sharp at its centre and 0.4 at its rim.
uint32_t mapSize(EnvironmentMap kind, uint32_t cubeSize) {
    return kind == EnvironmentMap::Sphere ? 2 * cubeSize : cubeSize;
}

}  // namespace

glm::mat4 environmentFrame(EnvironmentMap kind, const glm::mat4& view) {
    return kind == EnvironmentMap::Sphere ? glm::mat4(glm::mat3(view)) : glm::mat4(1.0f);
}

EnvironmentAtlas::EnvironmentAtlas(const Context& context, EnvironmentMap kind, const GpuImage& cube, VkSampler sampler)
    : kind_(kind), cubeSize_(cube.desc().width) {
    ImageDesc desc;
    desc.format = cube.desc().format;
    desc.width = desc.height = mapSize(kind, cubeSize_);
    desc.layers = layers(kind);
    desc.mipLevels = uint32_t(mipLayout(desc.width, desc.height).size());
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    image_ = GpuImage(context, desc);

    targets_ = LevelTargets(context.device(), cube, sampler, image_, 0, desc.mipLevels - 1);
    OneShotCommands commands(context);
    commands.run(
        [&](VkCommandBuffer cmd) { clearToBlack(cmd, image_.handle(), VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT); });
}

EnvironmentAtlas::EnvironmentAtlas(const Context& context, uint32_t size)
    : kind_(EnvironmentMap::Paraboloid), cubeSize_(size) {
    ImageDesc desc;
    desc.format = kProbeColorFormat;
    desc.width = desc.height = size;
    desc.layers = layers(kind_);
    desc.mipLevels = uint32_t(mipLayout(size, size).size());
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    image_ = GpuImage(context, desc);
    for (uint32_t layer = 0; layer < desc.layers; ++layer) {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = image_.handle();
        info.viewType = VK_IMAGE_VIEW_TYPE_2D;
        info.format = desc.format;
        info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
        layerViews_.push_back(createImageView(context.device(), info));
    }
    OneShotCommands commands(context);
    commands.run(
        [&](VkCommandBuffer cmd) { clearToBlack(cmd, image_.handle(), VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT); });
}

void EnvironmentAtlas::beginDrawing(VkCommandBuffer cmd) const {
    const uint32_t levels = image_.desc().mipLevels, layers = image_.desc().layers;
    // Every level is written whole: what the last frame's draws read of it can go.
    imageBarrier(cmd, {image_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers}});
    if (levels > 1)
        imageBarrier(cmd, {image_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_BLIT_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT, {VK_IMAGE_ASPECT_COLOR_BIT, 1, levels - 1, 0, layers}});
}

void EnvironmentAtlas::finishDrawing(VkCommandBuffer cmd) const {
    const uint32_t levels = image_.desc().mipLevels, layers = image_.desc().layers;
    imageBarrier(cmd, {image_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                       {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers}});
    for (uint32_t layer = 0; layer < layers; ++layer)
        blitMipChain(cmd, image_.handle(), image_.desc().width, levels, layer);
    imageBarrier(cmd, {image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

ResamplePass::ResamplePass(VkDevice device) : setLayout_(createLevelPassSetLayout(device)) {
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::ResampleConstants)};
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    layout_ = createPipelineLayout(device, {&setLayout, 1}, {&push, 1});
    const ShaderModule shader = createShaderModule(device, shaderCode(spirv_environment_resample_comp));
    pipeline_ = createComputePipeline(device, layout_.get(), shader.get());
}

void ResamplePass::record(VkCommandBuffer cmd, const EnvironmentAtlas& atlas, const glm::mat4& frame) const {
    const GpuImage& image = atlas.image();
    const uint32_t levels = image.desc().mipLevels, layers = image.desc().layers;
    // Every level is written whole: what the last frame's draws read of it can go.
    imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    const float sizeRatio = std::log2(float(image.desc().width) / float(atlas.cubeSize_));
    for (uint32_t level = 0; level < levels; ++level) {
        const VkDescriptorSet set = atlas.targets_.set(level);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set, 0, nullptr);
        gpu::ResampleConstants constants{};
        constants.environmentFrame = frame;
        constants.kind = atlas.kind() == EnvironmentMap::Sphere ? gpu::kEnvironmentSphere : gpu::kEnvironmentParaboloid;
        constants.size = int32_t(std::max(1u, image.desc().width >> level));
        constants.sourceLod = float(level) - sizeRatio;
        vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
        const uint32_t groups = (uint32_t(constants.size) + 7) / 8;
        vkCmdDispatch(cmd, groups, groups, layers);
    }
    imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

}  // namespace engine
