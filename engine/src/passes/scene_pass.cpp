#include "passes/scene_pass.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include <glm/gtc/matrix_inverse.hpp>

#include "passes/deform_pass.h"
#include "passes/pass_uniforms.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/vulkan/pipeline.h"

#include "spirv/background_frag.h"
#include "spirv/background_vert.h"

namespace engine {
namespace {

constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

void bindEnvironment(VkCommandBuffer cmd, VkPipelineLayout layout, VkDescriptorSet set) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, gpu::kEnvironmentSet, 1, &set, 0, nullptr);
}

void recordDraws(VkCommandBuffer cmd, const FrameInputs& frame, const ScenePass& pass, const DrawList& draws,
                 const LiveScene& live) {
    const Scene& scene = live.scene();
    const GpuScene& gpuScene = live.gpu();
    live.uniforms().bind(cmd, frame.layout, frame.slot, pass.uniforms);
    bindEnvironment(cmd, frame.layout, frame.staticEnvironment);
    VkDescriptorSet boundEnvironment = frame.staticEnvironment;

    gpu::DrawConstants constants{};
    VkDeviceSize offset = 0;
    VkBuffer vertexBuffer = gpuScene.vertexBuffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(cmd, gpuScene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    const DeformPass* deform = gpuScene.deformsInVertexShader() ? live.deformPass() : nullptr;
    if (deform) {
        const VkDescriptorSet set = deform->drawSet();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, frame.layout, gpu::kDeformSet, 1, &set, 0,
                                nullptr);
    }

    // Without probe owners' pipelines of their own, every draw's pipeline reads the probe's box.
    const bool probeReflectionsEverywhere =
        pass.probeReflections && live.probeCount() > 0 && !frame.settings->probeOwnerPipelines;
    int boundMaterial = -2;
    VkPipeline boundPipeline = VK_NULL_HANDLE;
    const PassPipelines& pipelines = *pass.pipelines;
    // Draws `items`, each with its material's pipeline, rigid or, for those
    // that deform as they draw, deforming.
    auto drawAll = [&](const std::vector<DrawItem>& items) {
        for (const DrawItem& item : items) {
            const int deformedIndex = deform ? gpuScene.deformedIndex(item.instance, item.primitive) : -1;
            const int materialIndex = item.primitive->material;
            const Material& material = materialIndex >= 0 ? scene.materials[materialIndex] : scene.defaultMaterial;
            // A probe's owner reflects the probe's capture, already at scene
            // radiance; everything else the static environment.
            const int probe = pass.probeReflections ? live.probeOf(item.instance) : -1;
            MaterialVariant key = gpuScene.materialVariant(materialIndex);
            key.reflectsProbe = probe >= 0 || probeReflectionsEverywhere;
            const auto& byMaterial = deformedIndex >= 0 ? pipelines.deformedMesh : pipelines.mesh;
            const VkPipeline pipeline = byMaterial.at(key).get();
            if (pipeline != boundPipeline) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                boundPipeline = pipeline;
            }
            if (materialIndex != boundMaterial) {
                VkDescriptorSet set = gpuScene.materialSet(materialIndex);
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, frame.layout, gpu::kMaterialSet, 1, &set,
                                        0, nullptr);
                vkCmdSetCullMode(cmd, material.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
                boundMaterial = materialIndex;
            }
            const VkDescriptorSet environment = probe >= 0 ? live.probeEnvironment(item.instance) : frame.staticEnvironment;
            if (environment != boundEnvironment) {
                bindEnvironment(cmd, frame.layout, environment);
                boundEnvironment = environment;
            }
            const glm::mat4& world = scene.meshInstances[item.instance].world;
            const float determinant = glm::determinant(glm::mat3(world));
            const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(world));
            constants.model = world;
            constants.normalColumn0 = normalMatrix[0];
            constants.normalColumn1 = normalMatrix[1];
            constants.normalColumn2 = normalMatrix[2];
            constants.determinantSign = determinant < 0.0f ? -1.0f : 1.0f;
            constants.environmentScale = probe >= 0 ? 1.0f : frame.environment.scale;
            constants.probe = probe;
            // glTF: a mirroring transform turns the winding around; so does
            // a cube face's projection.
            const bool clockwise = (determinant < 0.0f) != pass.mirrored;
            vkCmdSetFrontFace(cmd, clockwise ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            vkCmdPushConstants(cmd, frame.layout, kPushStages, 0, sizeof(constants), &constants);
            // A deforming draw's first instance selects its primitive's DeformConstants.
            vkCmdDrawIndexed(cmd, item.indexCount, 1, item.firstIndex,
                             gpuScene.vertexOffset(item.instance, item.primitive),
                             deformedIndex >= 0 ? deform->drawInstance(frame.slot, deformedIndex) : 0);
        }
    };
    drawAll(draws.opaque);
    drawAll(draws.mask);

    // The background only shades the pixels no surface covered.
    if (boundEnvironment != frame.staticEnvironment) bindEnvironment(cmd, frame.layout, frame.staticEnvironment);
    boundEnvironment = frame.staticEnvironment;
    boundMaterial = -2;
    constants = {};
    constants.environmentScale = frame.environment.scale;
    constants.probe = -1;
    vkCmdPushConstants(cmd, frame.layout, kPushStages, 0, sizeof(constants), &constants);
    const VkPipeline background = pass.hemisphere ? pipelines.hemisphereBackground.get() : pipelines.background.get();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, background);
    boundPipeline = background;
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdDraw(cmd, 3, 1, 0, 0);

    drawAll(draws.blend);
}

}  // namespace

PassPipelines createPassPipelines(VkDevice device, VkPipelineLayout layout, VkFormat colorFormat,
                                  VkSampleCountFlagBits samples, const ShadingVariant& variant, bool hemispheres) {
    ShaderModule vertexShader = createShaderModule(device, shaderCode(spirv_background_vert));
    ShaderModule fragmentShader = createShaderModule(device, shaderCode(spirv_background_frag));
    GraphicsPipelineDesc background;
    background.layout = layout;
    background.vertexShader = vertexShader.get();
    background.fragmentShader = fragmentShader.get();
    background.colorFormat = colorFormat;
    background.depthFormat = kDepthFormat;
    background.samples = samples;
    // At the far plane (depth 0, reversed), where the depth buffer is still clear.
    background.depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    background.depthWrite = false;
    background.fragmentConstants = specializationConstants(variant, MaterialVariant{});
    background.fragmentConstants.resize(gpu::kSpecHemisphere + 1);
    PassPipelines pipelines;
    pipelines.background = createGraphicsPipeline(device, background);
    if (hemispheres) {
        background.fragmentConstants[gpu::kSpecHemisphere] = 1;
        pipelines.hemisphereBackground = createGraphicsPipeline(device, background);
    }
    return pipelines;
}

void addMeshPipelines(PassPipelines& pipelines, VkDevice device, VkPipelineLayout layout, VkFormat colorFormat,
                      VkSampleCountFlagBits samples, const ShadingVariant& variant,
                      const std::vector<MaterialVariant>& materials) {
    struct Missing {
        MaterialVariant material;
        bool deforming;
        Pipeline pipeline;
    };
    std::vector<Missing> missing;
    for (const MaterialVariant& material : materials) {
        if (pipelines.mesh.contains(material)) continue;
        missing.push_back({material, false, {}});
        if (variant.deformingVertices) missing.push_back({material, true, {}});
    }
    // lavapipe spends some 20 ms of CPU on each pipeline it creates: they are
    // made on every core.
    if (missing.empty()) return;
    std::atomic<size_t> next = 0;
    std::mutex failureLock;
    std::exception_ptr failure;
    auto create = [&] {
        for (size_t i; (i = next++) < missing.size();) {
            try {
                missing[i].pipeline = createMeshPipeline(device, layout, colorFormat, kDepthFormat, samples, variant,
                                                         missing[i].material, missing[i].deforming);
            } catch (...) {
                const std::lock_guard lock(failureLock);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    const size_t threads = std::min<size_t>(missing.size(), std::max(1u, std::thread::hardware_concurrency()));
    {
        std::vector<std::jthread> helpers;  // joined as they go, even if starting one throws
        for (size_t i = 1; i < threads; ++i) helpers.emplace_back(create);
        create();
    }
    if (failure) std::rethrow_exception(failure);
    for (Missing& m : missing)
        (m.deforming ? pipelines.deformedMesh : pipelines.mesh).emplace(m.material, std::move(m.pipeline));
}

void beginDepthTestedRendering(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& color, VkImageView depthView,
                               uint32_t width, uint32_t height) {
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = depthView;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is the far plane

    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {width, height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void recordScenePass(VkCommandBuffer cmd, const FrameInputs& frame, const ScenePass& pass, const DrawList& draws,
                     const LiveScene& scene) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = pass.color;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // surfaces and background cover every pixel
    color.storeOp = pass.resolve ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    if (pass.resolve) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = pass.resolve;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    beginDepthTestedRendering(cmd, color, pass.depth, pass.width, pass.height);
    recordDraws(cmd, frame, pass, draws, scene);
    vkCmdEndRendering(cmd);
}

}  // namespace engine
