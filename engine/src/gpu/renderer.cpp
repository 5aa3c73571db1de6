#include "engine/renderer.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/commands.h"
#include "engine/context.h"
#include "engine/gpu_scene.h"
#include "engine/pipeline.h"
#include "engine/render_target.h"
#include "engine/environment_map.h"
#include "gpu/gpu_types.h"
#include "gpu/vk_check.h"

#include "spirv/background_frag.h"
#include "spirv/background_vert.h"
#include "spirv/mesh_frag.h"
#include "spirv/mesh_vert.h"

namespace engine {
static_assert(Renderer::kMaxLights == gpu::kMaxLights);

namespace {

template <size_t N>
ShaderCode code(const uint32_t (&words)[N]) {
    return {words, sizeof(words)};
}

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

gpu::Light packLight(const Light& light, const glm::mat4& world) {
    gpu::Light g{};
    int type = light.type == Light::Type::Directional ? gpu::kLightDirectional
               : light.type == Light::Type::Point     ? gpu::kLightPoint
                                                      : gpu::kLightSpot;
    glm::vec3 direction = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    direction = glm::length(direction) > 0.0f ? glm::normalize(direction) : glm::vec3(0, 0, -1);
    g.position = glm::vec4(glm::vec3(world[3]), float(type));
    g.direction = glm::vec4(direction, light.range);
    g.color = glm::vec4(light.color * light.intensity, 0.0f);
    float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
    float scale = 1.0f / std::max(0.001f, cosInner - cosOuter);
    g.spot = glm::vec4(scale, -cosOuter * scale, 0.0f, 0.0f);
    return g;
}

}  // namespace

Renderer::Renderer(const Context& context, VkSampleCountFlagBits samples) : context_(context), samples_(samples) {
    createLayouts();
    createPipelines();

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    frameStride_ = (sizeof(gpu::FrameUniforms) + alignment - 1) / alignment * alignment;
    frameUniforms_ = Buffer(context, frameStride_ * kFramesInFlight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);

    VkDevice device = context.device();
    std::array<VkDescriptorPoolSize, 2> sizes = {{{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight},
                                                  {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFramesInFlight}}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = kFramesInFlight;
    poolInfo.poolSizeCount = uint32_t(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
    descriptorPool_ = DescriptorPool(device, pool);

    std::array<VkDescriptorSetLayout, kFramesInFlight> layouts;
    layouts.fill(frameLayout_.get());
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = pool;
    allocInfo.descriptorSetCount = kFramesInFlight;
    allocInfo.pSetLayouts = layouts.data();
    VK_CHECK(vkAllocateDescriptorSets(device, &allocInfo, frameSets_.data()));
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        VkDescriptorBufferInfo bufferInfo{frameUniforms_.handle(), i * frameStride_, sizeof(gpu::FrameUniforms)};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = frameSets_[i];
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        write.pBufferInfo = &bufferInfo;
        vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
    }
}

void Renderer::createLayouts() {
    VkDevice device = context_.device();
    std::array<VkDescriptorSetLayoutBinding, 2> frameBindings = {{
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    }};
    VkDescriptorSetLayoutCreateInfo frameInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    frameInfo.bindingCount = uint32_t(frameBindings.size());
    frameInfo.pBindings = frameBindings.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &frameInfo, nullptr, &layout));
    frameLayout_ = DescriptorSetLayout(device, layout);

    std::array<VkDescriptorSetLayoutBinding, 1 + gpu::kTextureSlots> materialBindings{};
    materialBindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot)
        materialBindings[1 + slot] = {1 + slot, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                      VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo materialInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    materialInfo.bindingCount = uint32_t(materialBindings.size());
    materialInfo.pBindings = materialBindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(device, &materialInfo, nullptr, &layout));
    materialLayout_ = DescriptorSetLayout(device, layout);

    std::array<VkDescriptorSetLayout, 2> setLayouts = {frameLayout_.get(), materialLayout_.get()};
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu::DrawConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = uint32_t(setLayouts.size());
    layoutInfo.pSetLayouts = setLayouts.data();
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VkPipelineLayout pipelineLayout;
    VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pipelineLayout));
    pipelineLayout_ = PipelineLayout(device, pipelineLayout);
}

void Renderer::createPipelines() {
    VkDevice device = context_.device();
    ShaderModule meshVert = createShaderModule(device, code(spirv_mesh_vert));
    ShaderModule meshFrag = createShaderModule(device, code(spirv_mesh_frag));
    ShaderModule backgroundVert = createShaderModule(device, code(spirv_background_vert));
    ShaderModule backgroundFrag = createShaderModule(device, code(spirv_background_frag));

    GraphicsPipelineDesc mesh;
    mesh.layout = pipelineLayout_.get();
    mesh.vertexShader = meshVert.get();
    mesh.fragmentShader = meshFrag.get();
    mesh.vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    mesh.vertexAttributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv0)},
        {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv1)},
        {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)},
    };
    mesh.colorFormat = kColorFormat;
    mesh.depthFormat = kDepthFormat;
    mesh.samples = samples_;
    opaquePipeline_ = createGraphicsPipeline(device, mesh);

    GraphicsPipelineDesc blend = mesh;
    blend.depthWrite = false;
    blend.alphaBlend = true;
    blendPipeline_ = createGraphicsPipeline(device, blend);

    GraphicsPipelineDesc background;
    background.layout = pipelineLayout_.get();
    background.vertexShader = backgroundVert.get();
    background.fragmentShader = backgroundFrag.get();
    background.colorFormat = kColorFormat;
    background.depthFormat = kDepthFormat;
    background.samples = samples_;
    background.depthTest = false;
    background.depthWrite = false;
    backgroundPipeline_ = createGraphicsPipeline(device, background);
}

void Renderer::writeFrameUniforms(uint32_t frameSlot, const GpuScene& gpuScene, const View& view,
                                  const RenderSettings& settings) {
    const Scene& scene = gpuScene.scene();
    gpu::FrameUniforms u{};
    u.view = view.view;
    u.projection = view.projection;
    u.viewProjection = view.projection * view.view;
    u.inverseViewProjection = glm::inverse(u.viewProjection);
    u.cameraPosition = glm::vec4(view.eye, view.perspective ? 1.0f : 0.0f);
    u.cameraForward = glm::vec4(view.forward, 0.0f);
    // The gradient's cube map is remade only when its colours change; its
    // intensity scales the environment as the shaders sample it.
    SkyGradient colours = settings.sky;
    colours.intensity = 1.0f;
    if (!panorama_ && (!environment_ || !(environmentSky_ == colours))) {
        useEnvironment(std::make_unique<GpuEnvironment>(context_, cubeFromSky(colours, 64)));
        environmentSky_ = colours;
    }
    for (int i = 0; i < 9; ++i) u.irradianceSH[i] = glm::vec4(environment_->irradiance()[i], 0.0f);
    u.params = glm::vec4(std::exp2(settings.exposure), settings.sky.intensity, environment_->maxLod(), 0.0f);

    uint32_t lightCount = 0;
    for (const LightInstance& li : scene.lightInstances) {
        if (lightCount == gpu::kMaxLights) break;
        u.lights[lightCount++] = packLight(scene.lights[li.light], li.world);
    }
    if (scene.lightInstances.empty()) {
        // A scene without lights gets a key light from above the viewer's
        // left shoulder, so that shapes read at once.
        glm::vec3 right = glm::normalize(glm::cross(view.forward, view.up));
        glm::mat4 world = glm::inverse(glm::lookAt(glm::vec3(0.0f),
                                                   view.forward * 0.8f - view.up * 1.0f + right * 0.6f, view.up));
        Light key;
        key.intensity = 3.0f;
        u.lights[lightCount++] = packLight(key, world);
    }
    u.modes = glm::ivec4(int(lightCount), int(settings.tonemap), int(settings.debugView),
                         settings.normalMaps ? gpu::kFlagNormalMaps : 0);
    std::memcpy(static_cast<uint8_t*>(frameUniforms_.mapped()) + frameSlot * frameStride_, &u, sizeof(u));
}

void Renderer::setPanorama(const Image& panorama, uint32_t cubeSize) {
    useEnvironment(std::make_unique<GpuEnvironment>(context_, cubeFromPanorama(panorama, cubeSize)));
    panorama_ = true;
}

void Renderer::useEnvironment(std::unique_ptr<GpuEnvironment> environment) {
    // Frames in flight may still sample the old one through these sets.
    if (environment_) VK_CHECK(vkDeviceWaitIdle(context_.device()));
    environment_ = std::move(environment);
    for (VkDescriptorSet set : frameSets_) {
        VkDescriptorImageInfo imageInfo{environment_->sampler(), environment_->view(),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set;
        write.dstBinding = 1;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        write.pImageInfo = &imageInfo;
        vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
    }
}

void Renderer::collectDraws(const GpuScene& gpuScene, const glm::mat4& viewProjection, const glm::mat4& view,
                            bool cull) {
    const Scene& scene = gpuScene.scene();
    opaqueDraws_.clear();
    blendDraws_.clear();
    for (const MeshInstance& instance : scene.meshInstances) {
        const glm::mat4 clipFromObject = viewProjection * instance.world;
        for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
            if (primitive.indexCount == 0) continue;
            if (cull && outsideFrustum(primitive.bounds, clipFromObject)) continue;
            const Material& material =
                primitive.material >= 0 ? scene.materials[primitive.material] : scene.defaultMaterial;
            glm::vec3 center = glm::vec3(view * instance.world * glm::vec4(primitive.bounds.center(), 1.0f));
            DrawItem item{&primitive, &instance, -center.z};
            (material.alphaMode == AlphaMode::Blend ? blendDraws_ : opaqueDraws_).push_back(item);
        }
    }
    std::stable_sort(opaqueDraws_.begin(), opaqueDraws_.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.primitive->material < b.primitive->material; });
    std::stable_sort(blendDraws_.begin(), blendDraws_.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.depth > b.depth; });
}

void Renderer::recordDraws(VkCommandBuffer cmd, uint32_t frameSlot, const GpuScene& gpuScene) {
    const Scene& scene = gpuScene.scene();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 1, &frameSets_[frameSlot],
                            0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backgroundPipeline_.get());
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
            gpu::DrawConstants constants;
            constants.model = item.instance->world;
            const float determinant = glm::determinant(glm::mat3(item.instance->world));
            constants.normalMatrix = glm::mat4(glm::inverseTranspose(glm::mat3(item.instance->world)));
            constants.normalMatrix[3][3] = determinant < 0.0f ? -1.0f : 1.0f;
            // glTF: a mirroring transform turns the winding around.
            vkCmdSetFrontFace(cmd, determinant < 0.0f ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants), &constants);
            vkCmdDrawIndexed(cmd, item.primitive->indexCount, 1, item.primitive->firstIndex, 0, 0);
        }
    };
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaquePipeline_.get());
    drawAll(opaqueDraws_);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blendPipeline_.get());
    drawAll(blendDraws_);
}

void Renderer::record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene,
                      const View& view, const RenderSettings& settings) {
    writeFrameUniforms(frameSlot, scene, view, settings);
    collectDraws(scene, view.projection * view.view, view.view, true);
    recordPass(cmd, frameSlot, target, scene);
}

void Renderer::recordPass(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene) {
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

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = msaa ? target.multisampled().view() : target.color().view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the background covers every pixel
    color.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    if (msaa) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = target.color().view();
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth().view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is the far plane

    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {target.width(), target.height()}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    VkViewport viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {target.width(), target.height()}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    recordDraws(cmd, frameSlot, scene);
    vkCmdEndRendering(cmd);

    imageBarrier(cmd, {target.color().handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT});
}

void Renderer::warmUp(const GpuScene& scene) {
    RenderTarget target(context_, 8, 8, samples_);
    View view = viewFramingBounds(scene.scene().bounds, 0.8f, 1.0f);
    writeFrameUniforms(0, scene, view, RenderSettings{});
    OneShotCommands commands(context_);
    commands.run([&](VkCommandBuffer cmd) {
        // Every material once, unculled: one primitive per material suffices.
        collectDraws(scene, view.projection * view.view, view.view, false);
        auto onePerMaterial = [](std::vector<DrawItem>& items) {
            std::vector<DrawItem> kept;
            for (const DrawItem& item : items)
                if (std::none_of(kept.begin(), kept.end(), [&](const DrawItem& k) {
                        return k.primitive->material == item.primitive->material;
                    }))
                    kept.push_back(item);
            items = std::move(kept);
        };
        onePerMaterial(opaqueDraws_);
        onePerMaterial(blendDraws_);
        recordPass(cmd, 0, target, scene);
    });
}

}  // namespace engine
