#include "passes/probe_filter.h"

#include <algorithm>
#include <array>

#include "passes/level_targets.h"

#include "reflect/environment/cube_filter.h"
#include "reflect/environment/environment_map.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "upload/shader_types.h"

#include "spirv/probe_filter_comp.h"

namespace engine {
namespace {

// The face across each side of `face`: x = 0, x = size, y = 0, y = size.
std::array<uint32_t, 4> facesAcross(uint32_t face) {
    const int f = int(face);
    const auto beyond = [f](float s, float t) { return uint32_t(cubeFacePoint(cubeDirection(f, s, t)).face); };
    return {beyond(-0.25f, 0.5f), beyond(1.25f, 0.5f), beyond(0.5f, -0.25f), beyond(0.5f, 1.25f)};
}

// ProbeFilterConstants::edges for a level `reach` texels deep whose
// `changed` faces (a bit a face) were captured again: those whole, and
// strips along the sides the others share with them. A reach across a whole
// face may go on into the faces beyond, the opposite one included: then
// every face is filtered whole.
void setEdges(gpu::ProbeFilterConstants& constants, uint32_t changed, uint32_t reach) {
    const bool everywhere = changed != 0 && reach >= uint32_t(constants.size);
    for (uint32_t face = 0; face < 6; ++face) {
        const std::array<uint32_t, 4> across = facesAcross(face);
        for (uint32_t side = 0; side < 4; ++side) {
            const bool whole = everywhere || (changed & (1u << face)) != 0;
            const bool strip = (changed & (1u << across[side])) != 0;
            constants.edges[face * 4 + side] = whole ? constants.size : strip ? int32_t(reach) : 0;
        }
    }
}

}  // namespace

ProbeFilter::ProbeFilter(VkDevice device) : setLayout_(createLevelPassSetLayout(device)) {
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::ProbeFilterConstants)};
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    layout_ = createPipelineLayout(device, {&setLayout, 1}, {&push, 1});
    const ShaderModule shader = createShaderModule(device, shaderCode(spirv_probe_filter_comp));
    pipeline_ = createComputePipeline(device, layout_.get(), shader.get());
}

void ProbeFilter::record(VkCommandBuffer cmd, const EnvironmentProbe& probe, uint32_t changedFaces) const {
    const GpuImage& filtered = probe.sampled();
    const uint32_t levels = probe.filterTargets().count();
    const VkImageSubresourceRange written{VK_IMAGE_ASPECT_COLOR_BIT, 1, levels, 0, 6};
    // Read by the draws that reflect the probe, and by its sphere or
    // paraboloid map. What no changed face reaches keeps its texels.
    constexpr VkPipelineStageFlags2 kReaders =
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    imageBarrier(cmd, {filtered.handle(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL, kReaders,
                       VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       written});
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
        setEdges(constants, changedFaces, prefilterReach(level, probe.size()));
        vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
        const uint32_t groups = (uint32_t(constants.size) + 7) / 8;
        vkCmdDispatch(cmd, groups, groups, 6);
    }
    imageBarrier(cmd, {filtered.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, written});
}

}  // namespace engine
