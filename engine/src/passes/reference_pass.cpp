#include "reflect/passes/reference_pass.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>

#include "passes/environment_binding.h"
#include "passes/frame_uniforms.h"
#include "passes/reference_cube.h"
#include "passes/scene_pass.h"
#include "reference_interface.h"
#include "reflect/base/error.h"
#include "reflect/environment/environment_map.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "scene/draw_list.h"
#include "upload/material_model.h"

#include "spirv/reference_capture_frag.h"
#include "spirv/reference_capture_vert.h"
#include "spirv/reference_constant_frag.h"
#include "spirv/reference_constant_vert.h"
#include "spirv/reference_shade_frag.h"
#include "spirv/reference_shade_vert.h"

namespace engine {
namespace {

DescriptorSetLayout createViewSetLayout(VkDevice device) {
    const VkDescriptorSetLayoutBinding binding{gpu::kReferenceViewBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    return createDescriptorSetLayout(device, {&binding, 1});
}

// The renderer's vertex layout, of which the reference reads position,
// normal, tangent and the first uv set.
GraphicsPipelineDesc meshPipelineDesc(VkPipelineLayout layout, VkShaderModule vertex, VkShaderModule fragment,
                                      VkFormat colorFormat) {
    GraphicsPipelineDesc desc;
    desc.layout = layout;
    desc.vertexShader = vertex;
    desc.fragmentShader = fragment;
    desc.vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertexAttributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv0)},
    };
    desc.colorFormat = colorFormat;
    desc.depthFormat = kDepthFormat;
    return desc;
}

// Opaque surfaces write depth; blended ones blend "over" and do not, as in
// the renderer.
template <typename Pipelines>
Pipelines createPipelines(VkDevice device, VkPipelineLayout layout, ShaderCode vertexCode, ShaderCode fragmentCode,
                          VkFormat colorFormat) {
    const ShaderModule vertex = createShaderModule(device, vertexCode);
    const ShaderModule fragment = createShaderModule(device, fragmentCode);
    GraphicsPipelineDesc opaque = meshPipelineDesc(layout, vertex.get(), fragment.get(), colorFormat);
    GraphicsPipelineDesc blend = opaque;
    blend.depthWrite = false;
    blend.alphaBlend = true;
    return {createGraphicsPipeline(device, opaque), createGraphicsPipeline(device, blend)};
}

// As the renderer's probe captures choose it.
float captureNearPlane(const Bounds& sceneBounds) {
    const float diagonal = sceneBounds.empty() ? 1.0f : glm::length(sceneBounds.max - sceneBounds.min);
    return std::max(1e-6f, 1e-5f * diagonal);
}

struct Attachments {
    VkImageView color;
    VkImageView depth;
    uint32_t width, height;
};

void beginRendering(VkCommandBuffer cmd, const Attachments& target) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0.3f, 0.5f, 0.9f, 1.0f}};
    beginDepthTestedRendering(cmd, color, target.depth, target.width, target.height);
}

// A depth buffer is cleared by the pass that follows, after the previous
// pass's depth tests.
void depthAttachmentBarrier(VkCommandBuffer cmd, VkImage depth) {
    imageBarrier(cmd, {depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                       {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1}});
}

// How the draws of one reference pass are recorded.
struct DrawSettings {
    VkPipelineLayout layout;
    const glm::mat4* viewProjection;  // pushed with each draw (captures); nullptr: from the uniforms
    bool mirrored;                    // cube faces: the projection turns the winding around
    bool materials;                   // bind each draw's material set
    // The set a draw reflects; nullptr: none is bound.
    std::function<VkDescriptorSet(uint32_t instance)> environment;
};

void recordDraws(VkCommandBuffer cmd, const LiveScene& live, const DrawList& draws, VkPipeline opaque,
                 VkPipeline blend, const DrawSettings& settings) {
    const Scene& scene = live.scene();
    const VkDeviceSize offset = 0;
    const VkBuffer vertexBuffer = live.gpu().vertexBuffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(cmd, live.gpu().indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    gpu::ReferenceDraw constants{};
    if (settings.viewProjection) constants.viewProjection = *settings.viewProjection;
    int boundMaterial = -2;
    VkDescriptorSet boundEnvironment = VK_NULL_HANDLE;
    auto drawAll = [&](const std::vector<DrawItem>& items) {
        for (const DrawItem& item : items) {
            const int materialIndex = item.primitive->material;
            if (materialIndex != boundMaterial) {
                const Material& material = materialIndex >= 0 ? scene.materials[materialIndex] : scene.defaultMaterial;
                if (settings.materials) {
                    const VkDescriptorSet set = live.gpu().materialSet(materialIndex);
                    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, settings.layout,
                                            gpu::kReferenceMaterialSet, 1, &set, 0, nullptr);
                }
                vkCmdSetCullMode(cmd, material.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
                boundMaterial = materialIndex;
            }
            if (settings.environment) {
                const VkDescriptorSet environment = settings.environment(item.instance);
                if (environment != boundEnvironment) {
                    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, settings.layout,
                                            gpu::kReferenceEnvironmentSet, 1, &environment, 0, nullptr);
                    boundEnvironment = environment;
                }
            }
            const glm::mat4& world = scene.meshInstances[item.instance].world;
            const bool clockwise = (glm::determinant(glm::mat3(world)) < 0.0f) != settings.mirrored;
            vkCmdSetFrontFace(cmd, clockwise ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            constants.model = world;
            vkCmdPushConstants(cmd, settings.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants), &constants);
            // Deformed instances draw the posed vertices the renderer's last frame left
            // (their rest pose where the renderer deforms in its vertex shader).
            vkCmdDrawIndexed(cmd, item.indexCount, 1, item.firstIndex,
                             live.gpu().vertexOffset(item.instance, item.primitive), 0);
        }
    };
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaque);
    drawAll(draws.opaque);
    drawAll(draws.mask);  // the same triangles, without the cutout
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blend);
    drawAll(draws.blend);
}

}  // namespace

ReferencePass::ReferencePass(const Context& context, const LiveScene& scene)
    : context_(context),
      scene_(scene),
      viewLayout_(createViewSetLayout(context.device())),
      materialLayout_(createMaterialSetLayout(context.device())),
      environmentLayout_(createEnvironmentSetLayout(context.device())) {
    static_assert(gpu::kReferenceViewSet == 0 && gpu::kReferenceMaterialSet == 1 &&
                  gpu::kReferenceEnvironmentSet == 2);
    static_assert(sizeof(gpu::ReferenceDraw) <= 128, "the push constants every device has");
    VkDevice device = context.device();
    const std::array<VkDescriptorSetLayout, 3> setLayouts = {viewLayout_.get(), materialLayout_.get(),
                                                             environmentLayout_.get()};
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu::ReferenceDraw)};
    layout_ = createPipelineLayout(device, setLayouts, {&push, 1});

    uniforms_ = Buffer(context, sizeof(gpu::ReferenceUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
    viewPool_ = createDescriptorPool(device, 1, {&poolSize, 1});
    const VkDescriptorSetLayout viewLayout = viewLayout_.get();
    viewSet_ = allocateDescriptorSets(device, viewPool_.get(), {&viewLayout, 1})[0];
    const VkDescriptorBufferInfo bufferInfo{uniforms_.handle(), 0, sizeof(gpu::ReferenceUniforms)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = viewSet_;
    write.dstBinding = gpu::kReferenceViewBinding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);

    constant_ = createPipelines<Pipelines>(device, layout_.get(), shaderCode(spirv_reference_constant_vert),
                                           shaderCode(spirv_reference_constant_frag), kColorFormat);
    naive_ = createPipelines<Pipelines>(device, layout_.get(), shaderCode(spirv_reference_shade_vert),
                                        shaderCode(spirv_reference_shade_frag), kColorFormat);
    capture_ = createPipelines<Pipelines>(device, layout_.get(), shaderCode(spirv_reference_capture_vert),
                                          shaderCode(spirv_reference_capture_frag), kProbeColorFormat);

    // One level, sampled bilinearly, as a naive renderer would.
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = sampler.minFilter = VK_FILTER_LINEAR;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.maxLod = 0.0f;
    cubeSampler_ = createSampler(device, sampler);

    const uint32_t size = scene.probeSize();
    ImageDesc depth;
    depth.format = kDepthFormat;
    depth.width = depth.height = size;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    captureDepth_ = GpuImage(context, depth);
    surroundings_ = std::make_unique<ReferenceCube>(context, size, environmentLayout_.get(), cubeSampler_.get());
    for (uint32_t i = 0; i < scene.probeCount(); ++i)
        probes_.push_back(std::make_unique<ReferenceCube>(context, size, environmentLayout_.get(), cubeSampler_.get()));

    // Every cube holds a capture, and is ready to be sampled, before any
    // main pass; the capture pipelines are compiled here too.
    OneShotCommands commands(context);
    commands.run([&](VkCommandBuffer cmd) {
        recordCapture(cmd, *surroundings_, scene.scene().bounds.center(), -1);
        recordCaptures(cmd);
    });
}

ReferencePass::~ReferencePass() = default;

void ReferencePass::recordCaptures(VkCommandBuffer cmd) const {
    for (uint32_t i = 0; i < scene_.probeCount(); ++i)
        recordCapture(cmd, *probes_[i], scene_.probeCentre(i), scene_.probeOwner(i));
}

void ReferencePass::recordCapture(VkCommandBuffer cmd, const ReferenceCube& cube, const glm::vec3& centre,
                                  int owner) const {
    const Scene& scene = scene_.scene();
    const glm::mat4 projection = cubeFaceProjection(captureNearPlane(scene.bounds));
    DrawPolicy policy;
    policy.excludedInstance = owner;  // as in the renderer's captures
    cube.beginCapture(cmd);
    for (int face = 0; face < 6; ++face) {
        const glm::mat4 view = cubeFaceView(face, centre);
        const glm::mat4 viewProjection = projection * view;
        const DrawList draws = buildDrawList(scene, viewProjection, view, policy);
        depthAttachmentBarrier(cmd, captureDepth_.handle());
        beginRendering(cmd, {cube.faceView(face), captureDepth_.view(), cube.size(), cube.size()});
        DrawSettings settings{layout_.get(), &viewProjection, true, true, nullptr};
        recordDraws(cmd, scene_, draws, capture_.opaque.get(), capture_.blend.get(), settings);
        vkCmdEndRendering(cmd);
    }
    cube.finishCapture(cmd);
}

void ReferencePass::recordMain(VkCommandBuffer cmd, const RenderTarget& target, const View& view, Shading shading) {
    if (target.samples() != VK_SAMPLE_COUNT_1_BIT) throw Error("the reference pass draws into single-sample targets");
    const Scene& scene = scene_.scene();

    // The renderer's first light (its key light in a scene without lights).
    const std::array<glm::vec3, 9> noIrradiance{};
    const gpu::FrameUniforms frame = frameUniforms(scene, view, view, RenderSettings{}, {&noIrradiance, 0.0f}, false);
    gpu::ReferenceUniforms uniforms{};
    uniforms.viewProjection = view.projection * view.view;
    uniforms.eye = glm::vec4(view.eye, 1.0f);
    uniforms.lightDirection = glm::vec4(frame.lights[0].direction, 0.0f);
    std::memcpy(uniforms_.mapped(), &uniforms, sizeof(uniforms));

    const DrawList draws = buildDrawList(scene, uniforms.viewProjection, view.view, DrawPolicy{});
    // Earlier reads of the colour image (readback) finish before it is written again.
    imageBarrier(cmd, {target.color().handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
    depthAttachmentBarrier(cmd, target.depth().handle());
    beginRendering(cmd, {target.color().view(), target.depth().view(), target.width(), target.height()});
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), gpu::kReferenceViewSet, 1, &viewSet_,
                            0, nullptr);
    if (shading == Shading::Constant) {
        DrawSettings settings{layout_.get(), nullptr, false, false, nullptr};
        recordDraws(cmd, scene_, draws, constant_.opaque.get(), constant_.blend.get(), settings);
    } else {
        // A probe's owner reflects its probe's capture, as in the renderer.
        std::vector<int> probeOf(scene.meshInstances.size(), -1);
        for (uint32_t i = 0; i < scene_.probeCount(); ++i) probeOf[scene_.probeOwner(i)] = int(i);
        auto environment = [&](uint32_t instance) {
            return probeOf[instance] >= 0 ? probes_[probeOf[instance]]->set() : surroundings_->set();
        };
        DrawSettings settings{layout_.get(), nullptr, false, true, environment};
        recordDraws(cmd, scene_, draws, naive_.opaque.get(), naive_.blend.get(), settings);
    }
    vkCmdEndRendering(cmd);
    imageBarrier(cmd, {target.color().handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace engine
