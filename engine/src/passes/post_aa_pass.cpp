#include "passes/post_aa_pass.h"

#include <array>

#include "reflect/base/error.h"
#include "reflect/passes/render_target.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "upload/shader_types.h"

#include "spirv/downsample_frag.h"
#include "spirv/post_aa_vert.h"
#include "spirv/upscale_comp.h"

namespace engine {
namespace {

DescriptorSetLayout createPostSetLayout(VkDevice device) {
    const std::array<VkDescriptorSetLayoutBinding, 2> bindings = {{
        {gpu::kPostEncodedBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {gpu::kPostLinearBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    }};
    return createDescriptorSetLayout(device, bindings);
}

DescriptorSetLayout createUpscaleSetLayout(VkDevice device) {
    const std::array<VkDescriptorSetLayoutBinding, 2> bindings = {{
        {gpu::kUpscaleSceneBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {gpu::kUpscaleOutputBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
    }};
    return createDescriptorSetLayout(device, bindings);
}

// Points `set`'s two bindings at `images`, one each, of `types`.
void writeTwoImages(VkDevice device, VkDescriptorSet set, const std::array<uint32_t, 2>& bindings,
                    const std::array<VkDescriptorType, 2>& types, const std::array<VkDescriptorImageInfo, 2>& images) {
    std::array<VkWriteDescriptorSet, 2> writes{};
    for (uint32_t i = 0; i < 2; ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = set;
        writes[i].dstBinding = bindings[i];
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = types[i];
        writes[i].pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

// Bilinear between texel centres (FXAA reads between texels on purpose),
// clamped at the borders, one level.
GpuSampler createPostSampler(VkDevice device) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = 0.0f;
    return createSampler(device, info);
}

Pipeline createDownsamplePipeline(VkDevice device, VkPipelineLayout layout) {
    ShaderModule vertex = createShaderModule(device, shaderCode(spirv_post_aa_vert));
    ShaderModule fragment = createShaderModule(device, shaderCode(spirv_downsample_frag));
    GraphicsPipelineDesc desc;
    desc.layout = layout;
    desc.vertexShader = vertex.get();
    desc.fragmentShader = fragment.get();
    desc.colorFormat = kColorBytesFormat;  // the shader writes encoded values
    return createGraphicsPipeline(device, desc);
}

}  // namespace

PostAaPass::PostAaPass(const Context& context, uint32_t framesInFlight)
    : device_(context.device()),
      setLayout_(createPostSetLayout(device_)),
      sampler_(createPostSampler(device_)),
      fxaa_(context, framesInFlight) {
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::PostConstants)};
    layout_ = createPipelineLayout(device_, {&setLayout, 1}, {&push, 1});
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * framesInFlight};
    pool_ = createDescriptorPool(device_, framesInFlight, {&size, 1});
    const std::vector<VkDescriptorSetLayout> layouts(framesInFlight, setLayout);
    sets_ = allocateDescriptorSets(device_, pool_.get(), layouts);

    downsample_ = createDownsamplePipeline(device_, layout_.get());

    upscaleSetLayout_ = createUpscaleSetLayout(device_);
    const VkDescriptorSetLayout upscaleSetLayout = upscaleSetLayout_.get();
    const VkPushConstantRange upscalePush{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::PostConstants)};
    upscaleLayout_ = createPipelineLayout(device_, {&upscaleSetLayout, 1}, {&upscalePush, 1});
    const std::array<VkDescriptorPoolSize, 2> upscaleSizes = {{
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, framesInFlight},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, framesInFlight},
    }};
    upscalePool_ = createDescriptorPool(device_, framesInFlight, upscaleSizes);
    upscaleSets_ = allocateDescriptorSets(device_, upscalePool_.get(),
                                          std::vector<VkDescriptorSetLayout>(framesInFlight, upscaleSetLayout));
    ShaderModule upscale = createShaderModule(device_, shaderCode(spirv_upscale_comp));
    upscale_ = createComputePipeline(device_, upscaleLayout_.get(), upscale.get());
}

void PostAaPass::recordUpscale(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target,
                               VkExtent2D drawn) const {
    const VkDescriptorSet set = upscaleSets_.at(frameSlot);
    writeTwoImages(device_, set, {gpu::kUpscaleSceneBinding, gpu::kUpscaleOutputBinding},
                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                   {{{sampler_.get(), target.sceneBytesView(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                     {VK_NULL_HANDLE, target.colorBytesView(), VK_IMAGE_LAYOUT_GENERAL}}});

    // Earlier reads of the result (readback, copy) finish before it is written again.
    const GpuImage& color = target.color();
    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, upscale_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, upscaleLayout_.get(), gpu::kUpscaleSet, 1, &set, 0,
                            nullptr);
    const gpu::PostConstants constants{1, int32_t(drawn.width), int32_t(drawn.height)};
    vkCmdPushConstants(cmd, upscaleLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
    // One invocation per drawn texel, and one before the first.
    vkCmdDispatch(cmd, (drawn.width + 8) / 8, (drawn.height + 8) / 8, 1);
    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

void PostAaPass::record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, VkExtent2D drawn) const {
    if (target.postFilter() == PostFilter::None) throw Error("the post pass needs a target with a post filter");
    if (drawn.width != target.sceneWidth() || drawn.height != target.sceneHeight())
        return recordUpscale(cmd, frameSlot, target, drawn);
    if (target.postFilter() == PostFilter::Fxaa) return fxaa_.record(cmd, frameSlot, target, sampler_.get());
    const VkDescriptorSet set = sets_.at(frameSlot);
    writeTwoImages(device_, set, {gpu::kPostEncodedBinding, gpu::kPostLinearBinding},
                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                   {{{sampler_.get(), target.sceneBytesView(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                     {sampler_.get(), target.scene().view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}}});

    // Earlier reads of the result (readback, copy) finish before it is written again.
    const GpuImage& color = target.color();
    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});

    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = target.colorBytesView();
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the triangle covers every pixel
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {target.width(), target.height()}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &attachment;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {target.width(), target.height()}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, downsample_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), gpu::kPostSet, 1, &set, 0, nullptr);
    const gpu::PostConstants constants{int32_t(target.supersampling()), int32_t(drawn.width), int32_t(drawn.height)};
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(constants), &constants);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);

    imageBarrier(cmd, {color.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace engine
