// Renderer: what one pass draws, and how it is recorded.

#include <algorithm>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/commands.h"
#include "engine/gpu_scene.h"
#include "engine/render_target.h"
#include "engine/renderer.h"
#include "gpu/environment_binding.h"
#include "gpu/gpu_types.h"

namespace engine {
namespace {

// A box is invisible when all its corners lie outside one clip plane. The
// planes are linear in homogeneous clip space, so the test holds whatever the
// sign of w.
bool outsideFrustum(const Bounds& bounds, const glm::mat4& clipFromObject) {
    glm::vec4 corners[8];
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p((i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                    (i & 4) ? bounds.max.z : bounds.min.z);
        corners[i] = clipFromObject * glm::vec4(p, 1.0f);
    }
    auto allOutside = [&](auto outside) {
        for (const glm::vec4& c : corners)
            if (!outside(c)) return false;
        return true;
    };
    return allOutside([](const glm::vec4& c) { return c.x < -c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.x > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y < -c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.z > c.w; }) ||  // nearer than the near plane
           allOutside([](const glm::vec4& c) { return c.z < 0.0f; });   // beyond the far plane
}

// Keeps the first primitive of each material.
template <typename Item>
void keepOnePerMaterial(std::vector<Item>& items) {
    std::vector<Item> kept;
    for (const Item& item : items)
        if (std::none_of(kept.begin(), kept.end(),
                         [&](const Item& k) { return k.primitive->material == item.primitive->material; }))
            kept.push_back(item);
    items = std::move(kept);
}

}  // namespace

void Renderer::collectDraws(const GpuScene& gpuScene, const glm::mat4& viewProjection, const glm::mat4& view,
                            int excludedInstance) {
    const Scene& scene = gpuScene.scene();
    opaqueDraws_.clear();
    blendDraws_.clear();
    for (size_t i = 0; i < scene.meshInstances.size(); ++i) {
        if (int(i) == excludedInstance) continue;
        const MeshInstance& instance = scene.meshInstances[i];
        const glm::mat4 clipFromObject = viewProjection * instance.world;
        for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
            if (primitive.indexCount == 0) continue;
            if (!warming_ && outsideFrustum(primitive.bounds, clipFromObject)) continue;
            const Material& material =
                primitive.material >= 0 ? scene.materials[primitive.material] : scene.defaultMaterial;
            glm::vec3 center = glm::vec3(view * instance.world * glm::vec4(primitive.bounds.center(), 1.0f));
            DrawItem item{&primitive, uint32_t(i), -center.z};
            (material.alphaMode == AlphaMode::Blend ? blendDraws_ : opaqueDraws_).push_back(item);
        }
    }
    if (warming_) {
        keepOnePerMaterial(opaqueDraws_);
        keepOnePerMaterial(blendDraws_);
    }
    std::stable_sort(opaqueDraws_.begin(), opaqueDraws_.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.primitive->material < b.primitive->material; });
    std::stable_sort(blendDraws_.begin(), blendDraws_.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.depth > b.depth; });
}

void Renderer::recordDraws(VkCommandBuffer cmd, uint32_t frameSlot, const GpuScene& gpuScene, const Pass& pass) {
    const Scene& scene = gpuScene.scene();
    const uint32_t uniformOffset = uint32_t((size_t(frameSlot) * passesPerSlot_ + pass.uniforms) * frameStride_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 1, &frameSet_, 1,
                            &uniformOffset);
    VkDescriptorSet staticEnvironment = environmentBinding_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 2, 1, &staticEnvironment, 0,
                            nullptr);
    VkDescriptorSet boundEnvironment = staticEnvironment;

    gpu::DrawConstants constants{};
    constants.environment = glm::vec4(environmentScale_, 0.0f, 0.0f, 0.0f);
    vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(constants), &constants);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelines->background.get());
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdDraw(cmd, 3, 1, 0, 0);

    VkDeviceSize offset = 0;
    VkBuffer vertexBuffer = gpuScene.vertexBuffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(cmd, gpuScene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);

    int boundMaterial = -2;
    auto drawAll = [&](const std::vector<DrawItem>& items) {
        for (const DrawItem& item : items) {
            const int materialIndex = item.primitive->material;
            const Material& material = materialIndex >= 0 ? scene.materials[materialIndex] : scene.defaultMaterial;
            if (materialIndex != boundMaterial) {
                VkDescriptorSet set = gpuScene.materialSet(materialIndex);
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 1, 1, &set, 0,
                                        nullptr);
                vkCmdSetCullMode(cmd, material.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
                boundMaterial = materialIndex;
            }
            // A probe's owner reflects the probe's capture, already at scene
            // radiance; everything else the static environment.
            const int probe = pass.probeReflections ? probeOfInstance_[item.instance] : -1;
            VkDescriptorSet environment = probe >= 0 ? probeBindings_[probe]->set() : staticEnvironment;
            if (environment != boundEnvironment) {
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 2, 1,
                                        &environment, 0, nullptr);
                boundEnvironment = environment;
            }
            const glm::mat4& world = scene.meshInstances[item.instance].world;
            const float determinant = glm::determinant(glm::mat3(world));
            const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(world));
            constants.model = world;
            for (int c = 0; c < 3; ++c) constants.normalColumns[c] = glm::vec4(normalMatrix[c], 0.0f);
            constants.normalColumns[0].w = determinant < 0.0f ? -1.0f : 1.0f;
            constants.environment.x = probe >= 0 ? 1.0f : environmentScale_;
            // glTF: a mirroring transform turns the winding around; so does
            // a cube face's projection.
            const bool clockwise = (determinant < 0.0f) != pass.mirrored;
            vkCmdSetFrontFace(cmd, clockwise ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                               0, sizeof(constants), &constants);
            vkCmdDrawIndexed(cmd, item.primitive->indexCount, 1, item.primitive->firstIndex, 0, 0);
        }
    };
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelines->opaque.get());
    drawAll(opaqueDraws_);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelines->blend.get());
    drawAll(blendDraws_);
}

void Renderer::recordRendering(VkCommandBuffer cmd, uint32_t frameSlot, const GpuScene& scene, const Pass& pass) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = pass.color;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the background covers every pixel
    color.storeOp = pass.resolve ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    if (pass.resolve) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = pass.resolve;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = pass.depth;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is the far plane

    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {pass.width, pass.height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    VkViewport viewport{0.0f, 0.0f, float(pass.width), float(pass.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {pass.width, pass.height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    recordDraws(cmd, frameSlot, scene, pass);
    vkCmdEndRendering(cmd);
}

void Renderer::recordMainPass(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target,
                              const GpuScene& scene, bool probeReflections) {
    const bool msaa = target.samples() != VK_SAMPLE_COUNT_1_BIT;
    // Earlier reads of the result (readback, blit) finish before it is written again.
    imageBarrier(cmd, {target.color().handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
    if (msaa)
        imageBarrier(cmd, {target.multisampled().handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
    imageBarrier(cmd, {target.depth().handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                       {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1}});

    Pass pass{};
    pass.pipelines = &mainPipelines_;
    pass.color = msaa ? target.multisampled().view() : target.color().view();
    pass.resolve = msaa ? target.color().view() : VK_NULL_HANDLE;
    pass.depth = target.depth().view();
    pass.width = target.width();
    pass.height = target.height();
    pass.uniforms = 0;
    pass.mirrored = false;
    pass.probeReflections = probeReflections;
    recordRendering(cmd, frameSlot, scene, pass);

    imageBarrier(cmd, {target.color().handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace engine
