#include "passes/fxaa_pass.h"

#include <array>
#include <cstddef>

#include "reflect/passes/render_target.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "upload/shader_types.h"

#include "spirv/fxaa_edges_comp.h"
#include "spirv/fxaa_filter_comp.h"

namespace engine {
namespace {

constexpr std::array<VkDescriptorType, 4> kBindingTypes = {
    VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,  // kPostEncodedBinding
    VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,  // kPostLinearBinding
    VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,           // kPostOutputBinding
    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,          // kPostEdgesBinding
};
static_assert(gpu::kPostEncodedBinding == 0 && gpu::kPostLinearBinding == 1 && gpu::kPostOutputBinding == 2 &&
              gpu::kPostEdgesBinding == 3);
// The list's header is the filter's indirect dispatch.
static_assert(offsetof(gpu::FxaaEdgeListHeader, groupsX) == offsetof(VkDispatchIndirectCommand, x) &&
              offsetof(gpu::FxaaEdgeListHeader, groupsZ) == offsetof(VkDispatchIndirectCommand, z));

DescriptorSetLayout createSetLayout(VkDevice device) {
    std::array<VkDescriptorSetLayoutBinding, kBindingTypes.size()> bindings{};
    for (uint32_t b = 0; b < bindings.size(); ++b)
        bindings[b] = {b, kBindingTypes[b], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    return createDescriptorSetLayout(device, bindings);
}

Pipeline createPipeline(VkDevice device, VkPipelineLayout layout, ShaderCode code) {
    ShaderModule shader = createShaderModule(device, code);
    return createComputePipeline(device, layout, shader.get());
}

uint32_t groupsFor(uint32_t pixels) {
    const uint32_t perGroup = 8 * gpu::kFxaaBlockSide;  // fxaa_edges.comp's workgroups are 8 x 8 blocks
    return (pixels + perGroup - 1) / perGroup;
}

}  // namespace

FxaaPass::FxaaPass(const Context& context, uint32_t framesInFlight)
    : device_(context.device()), setLayout_(createSetLayout(device_)) {
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    layout_ = createPipelineLayout(device_, {&setLayout, 1}, {});
    const std::array<VkDescriptorPoolSize, 3> sizes = {{
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * framesInFlight},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, framesInFlight},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, framesInFlight},
    }};
    pool_ = createDescriptorPool(device_, framesInFlight, sizes);
    sets_ = allocateDescriptorSets(device_, pool_.get(), std::vector<VkDescriptorSetLayout>(framesInFlight, setLayout));
    edges_ = createPipeline(device_, layout_.get(), shaderCode(spirv_fxaa_edges_comp));
    filter_ = createPipeline(device_, layout_.get(), shaderCode(spirv_fxaa_filter_comp));
}

void FxaaPass::record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, VkSampler sampler) const {
    const VkDescriptorSet set = sets_.at(frameSlot);
    const std::array<VkDescriptorImageInfo, 3> images = {{
        {sampler, target.sceneBytesView(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {sampler, target.scene().view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {VK_NULL_HANDLE, target.colorBytesView(), VK_IMAGE_LAYOUT_GENERAL},
    }};
    const VkDescriptorBufferInfo edgeList{target.edgeList().handle(), 0, VK_WHOLE_SIZE};
    std::array<VkWriteDescriptorSet, kBindingTypes.size()> writes{};
    for (uint32_t b = 0; b < writes.size(); ++b) {
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = set;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = kBindingTypes[b];
        if (b < images.size())
            writes[b].pImageInfo = &images[b];
        else
            writes[b].pBufferInfo = &edgeList;
    }
    vkUpdateDescriptorSets(device_, uint32_t(writes.size()), writes.data(), 0, nullptr);

    // The list starts empty, once the last frame's filter has read it; the
    // filter's dispatch starts at (0, 1, 1) and grows as edges are found.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const gpu::FxaaEdgeListHeader empty{0, 1, 1, 0};
    vkCmdUpdateBuffer(cmd, target.edgeList().handle(), 0, sizeof(empty), &empty);

    // The colour image starts as the scene image. Earlier reads of it
    // (readback, copy) finish before it is written again.
    const GpuImage& scene = target.scene();
    const GpuImage& color = target.color();
    imageBarrier(cmd, {scene.handle(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkImageCopy copy{};
    copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.dstSubresource = copy.srcSubresource;
    copy.extent = {target.width(), target.height(), 1};
    vkCmdCopyImage(cmd, scene.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, color.handle(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    imageBarrier(cmd, {scene.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), gpu::kPostSet, 1, &set, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, edges_.get());
    vkCmdDispatch(cmd, groupsFor(target.width()), groupsFor(target.height()), 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, filter_.get());
    vkCmdDispatchIndirect(cmd, target.edgeList().handle(), 0);

    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace engine
