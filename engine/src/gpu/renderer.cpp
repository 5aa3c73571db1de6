#include "engine/renderer.h"

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/context.h"
#include "engine/cube_readback.h"
#include "engine/error.h"
#include "engine/gpu_scene.h"
#include "engine/pipeline.h"
#include "engine/render_target.h"
#include "gpu/environment_binding.h"
#include "gpu/gpu_timer.h"
#include "gpu/gpu_types.h"
#include "engine/vk_check.h"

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

// Timestamps: frame start, probes done, main pass done.
constexpr uint32_t kTimerMarks = 3;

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
    mainPipelines_ = createPipelines(kColorFormat, samples_);
    timer_ = std::make_unique<GpuTimer>(context, kFramesInFlight, kTimerMarks);
    environmentBinding_ = std::make_unique<EnvironmentBinding>(context, environmentLayout_.get());

    descriptorPool_ = allocateSingleSet(context.device(), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                                        frameLayout_.get(), frameSet_);

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    frameStride_ = (sizeof(gpu::FrameUniforms) + alignment - 1) / alignment * alignment;
    allocateFrameUniforms(1);
}

Renderer::~Renderer() = default;

void Renderer::createLayouts() {
    VkDevice device = context_.device();
    // Every pass's uniforms live in one buffer; a dynamic offset picks the pass.
    VkDescriptorSetLayoutBinding frameBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
                                              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo frameInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    frameInfo.bindingCount = 1;
    frameInfo.pBindings = &frameBinding;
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

    environmentLayout_ = createEnvironmentSetLayout(device);

    std::array<VkDescriptorSetLayout, 3> setLayouts = {frameLayout_.get(), materialLayout_.get(),
                                                       environmentLayout_.get()};
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                             sizeof(gpu::DrawConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = uint32_t(setLayouts.size());
    layoutInfo.pSetLayouts = setLayouts.data();
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VkPipelineLayout pipelineLayout;
    VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pipelineLayout));
    pipelineLayout_ = PipelineLayout(device, pipelineLayout);
}

Renderer::PipelineSet Renderer::createPipelines(VkFormat colorFormat, VkSampleCountFlagBits samples) const {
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
    mesh.colorFormat = colorFormat;
    mesh.depthFormat = kDepthFormat;
    mesh.samples = samples;

    GraphicsPipelineDesc blend = mesh;
    blend.depthWrite = false;
    blend.alphaBlend = true;

    GraphicsPipelineDesc background;
    background.layout = pipelineLayout_.get();
    background.vertexShader = backgroundVert.get();
    background.fragmentShader = backgroundFrag.get();
    background.colorFormat = colorFormat;
    background.depthFormat = kDepthFormat;
    background.samples = samples;
    background.depthTest = false;
    background.depthWrite = false;

    PipelineSet set;
    set.opaque = createGraphicsPipeline(device, mesh);
    set.blend = createGraphicsPipeline(device, blend);
    set.background = createGraphicsPipeline(device, background);
    return set;
}

void Renderer::allocateFrameUniforms(uint32_t passesPerSlot) {
    if (passesPerSlot == passesPerSlot_) return;
    passesPerSlot_ = passesPerSlot;
    frameUniforms_ = Buffer(context_, frameStride_ * passesPerSlot * kFramesInFlight,
                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    VkDescriptorBufferInfo bufferInfo{frameUniforms_.handle(), 0, sizeof(gpu::FrameUniforms)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = frameSet_;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
}

void Renderer::ensureEnvironment(const RenderSettings& settings) {
    // The gradient's cube map is remade only when its colours change; its
    // intensity scales the environment as the shaders sample it.
    SkyGradient colours = settings.sky;
    colours.intensity = 1.0f;
    if (!panorama_ && (!environment_ || !(environmentSky_ == colours))) {
        useEnvironment(std::make_unique<GpuEnvironment>(context_, cubeFromSky(colours, 64)));
        environmentSky_ = colours;
    }
    environmentScale_ = settings.environment ? settings.sky.intensity : 0.0f;
}

void Renderer::writeFrameUniforms(uint32_t frameSlot, uint32_t pass, const GpuScene& gpuScene, const View& view,
                                  const View& lightingView, const RenderSettings& settings, bool capture) {
    const Scene& scene = gpuScene.scene();
    gpu::FrameUniforms u{};
    u.view = view.view;
    u.projection = view.projection;
    u.viewProjection = view.projection * view.view;
    u.inverseViewProjection = glm::inverse(u.viewProjection);
    u.cameraPosition = glm::vec4(view.eye, view.perspective ? 1.0f : 0.0f);
    u.cameraForward = glm::vec4(view.forward, 0.0f);
    for (int i = 0; i < 9; ++i) u.irradianceSH[i] = glm::vec4(environment_->irradiance()[i], 0.0f);
    // Probes capture scene-linear radiance; exposure and tone mapping apply
    // once, in the main pass.
    u.params = glm::vec4(capture ? 1.0f : std::exp2(settings.exposure), environmentScale_, 0.0f, 0.0f);

    uint32_t lightCount = 0;
    for (const LightInstance& li : scene.lightInstances) {
        if (lightCount == gpu::kMaxLights) break;
        u.lights[lightCount++] = packLight(scene.lights[li.light], li.world);
    }
    if (scene.lightInstances.empty()) {
        // A scene without lights gets a key light from above the viewer's
        // left shoulder, so that shapes read at once; probes see the same light.
        glm::vec3 right = glm::normalize(glm::cross(lightingView.forward, lightingView.up));
        glm::mat4 world = glm::inverse(glm::lookAt(
            glm::vec3(0.0f), lightingView.forward * 0.8f - lightingView.up * 1.0f + right * 0.6f, lightingView.up));
        Light key;
        key.intensity = 3.0f;
        u.lights[lightCount++] = packLight(key, world);
    }
    u.modes = glm::ivec4(int(lightCount), capture ? gpu::kTonemapCapture : int(settings.tonemap),
                         capture ? 0 : int(settings.debugView), settings.normalMaps ? gpu::kFlagNormalMaps : 0);
    const size_t offset = (size_t(frameSlot) * passesPerSlot_ + pass) * frameStride_;
    std::memcpy(static_cast<uint8_t*>(frameUniforms_.mapped()) + offset, &u, sizeof(u));
}

void Renderer::setPanorama(const RadianceImage& panorama, uint32_t cubeSize) {
    useEnvironment(std::make_unique<GpuEnvironment>(context_, cubeFromPanorama(panorama, cubeSize)));
    panorama_ = true;
}

void Renderer::useEnvironment(std::unique_ptr<GpuEnvironment> environment) {
    // Frames in flight may still sample the old one through the set.
    if (environment_) VK_CHECK(vkDeviceWaitIdle(context_.device()));
    environment_ = std::move(environment);
    environmentBinding_->bind(context_.device(), environment_->view(), environment_->sampler());
}

std::optional<FrameTimings> Renderer::timings(uint32_t frameSlot) const {
    std::optional<std::vector<double>> ms = timer_->intervals(frameSlot);
    if (!ms) return std::nullopt;
    return FrameTimings{probesInSlot_[frameSlot], (*ms)[0], (*ms)[1]};
}

CubeFaces Renderer::readEnvironment() const {
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    return readCubeFaces(context_, environment_->image());
}

void Renderer::record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene,
                      const View& view, const RenderSettings& settings) {
    if (frameSlot >= kFramesInFlight) throw Error("frame slot " + std::to_string(frameSlot) + " does not exist");
    ensureEnvironment(settings);
    timer_->reset(cmd, frameSlot);
    timer_->mark(cmd, frameSlot, 0);
    const bool liveProbes = settings.reflections && hasProbesFor(scene);
    probesInSlot_[frameSlot] = liveProbes ? probeCount() : 0;
    if (liveProbes) {
        const Scene& s = scene.scene();
        for (size_t i = 0; i < probes_.size(); ++i) {
            const int owner = sites_[i].instance;
            const glm::vec3 centre = probeOptions_.position.value_or(instanceCentre(s, s.meshInstances[owner]));
            recordProbeUpdate(cmd, frameSlot, *probes_[i], centre, owner, 1 + uint32_t(i) * 6, scene, view, settings);
        }
    }
    timer_->mark(cmd, frameSlot, 1);
    writeFrameUniforms(frameSlot, 0, scene, view, view, settings, false);
    collectDraws(scene, view.projection * view.view, view.view, -1);
    recordMainPass(cmd, frameSlot, target, scene, liveProbes);
    timer_->mark(cmd, frameSlot, 2);
}

}  // namespace engine
