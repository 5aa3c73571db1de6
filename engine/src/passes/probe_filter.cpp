#include "passes/probe_filter.h"

#include <algorithm>

#include "passes/level_targets.h"

#include "reflect/environment/cube_filter.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "upload/shader_types.h"

#include "spirv/probe_filter_comp.h"

namespace engine {

ProbeFilter::ProbeFilter(VkDevice device) : setLayout_(createLevelPassSetLayout(device)) {
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::ProbeFilterConstants)};
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    layout_ = createPipelineLayout(device, {&setLayout, 1}, {&push, 1});
    const ShaderModule shader = createShaderModule(device, shaderCode(spirv_probe_filter_comp));
    pipeline_ = createComputePipeline(device, layout_.get(), shader.get());
}

void ProbeFilter::record(VkCommandBuffer cmd, const EnvironmentProbe& probe) const {
    const GpuImage& filtered = probe.sampled();
    const uint32_t levels = probe.filterTargets().count();
    // Every level is written whole: what the last frame's draws read of it can go.
    const VkImageSubresourceRange written{VK_IMAGE_ASPECT_COLOR_BIT, 1, levels, 0, 6};
    // Read by the draws that reflect the probe, and by its sphere or paraboloid map.
    constexpr VkPipelineStageFlags2 kReaders =
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    imageBarrier(cmd, {filtered.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, kReaders, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, written});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    for (uint32_t level = 1; level <= levels; ++level) {
        const VkDescriptorSet set = probe.filterTargets().set(level);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set, 0, nullptr);
        gpu::ProbeFilterConstants constants{};
        constants.level = int32_t(level);
        constants.size = int32_t(std::max(1u, probe.size() >> level));
        constants.sourceSize = int32_t(probe.size());
        constants.roughness = mipLevelRoughness(level, probe.size());
        constants.samples = int32_t(prefilterSamples(constants.roughness));
        vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
        const uint32_t groups = (uint32_t(constants.size) + 7) / 8;
        vkCmdDispatch(cmd, groups, groups, 6);
    }
    imageBarrier(cmd, {filtered.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, written});
}

}  // namespace engine
