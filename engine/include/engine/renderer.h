#pragma once
// The forward renderer: pipelines made once, per-frame uniforms, and the
// recording of one frame (background, opaque and masked surfaces, then
// blended surfaces back to front) into an offscreen target.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/camera.h"
#include "engine/gpu_environment.h"
#include "engine/render_settings.h"
#include "engine/resources.h"
#include "engine/scene.h"

namespace engine {

class Context;
class GpuScene;
class RenderTarget;

class Renderer {
public:
    static constexpr uint32_t kFramesInFlight = 2;
    // Punctual lights shaded per frame; a scene's further lights are ignored.
    static constexpr uint32_t kMaxLights = 8;

    Renderer(const Context& context, VkSampleCountFlagBits samples);

    VkDescriptorSetLayout materialSetLayout() const { return materialLayout_.get(); }

    // The environment (background, reflections, ambient light) becomes this
    // equirectangular panorama instead of RenderSettings::sky's gradient.
    void setPanorama(const Image& panorama, uint32_t cubeSize = 256);

    // lavapipe compiles shaders at their first draw, specialised for the
    // textures and samplers bound: draw every material once into a tiny
    // target so that the first real frame pays nothing.
    void warmUp(const GpuScene& scene);

    // Records one frame into `target`; frameSlot (< kFramesInFlight) picks the
    // uniform buffer, which must not be in use by the GPU. On return the
    // target's colour image is in TRANSFER_SRC_OPTIMAL.
    void record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene,
                const View& view, const RenderSettings& settings);

private:
    struct DrawItem {
        const Primitive* primitive;
        const MeshInstance* instance;
        float depth;  // view-space distance, for sorting blended surfaces
    };
    void createLayouts();
    void createPipelines();
    void writeFrameUniforms(uint32_t frameSlot, const GpuScene& scene, const View& view, const RenderSettings& settings);
    void collectDraws(const GpuScene& scene, const glm::mat4& viewProjection, const glm::mat4& view, bool cull);
    void recordDraws(VkCommandBuffer cmd, uint32_t frameSlot, const GpuScene& scene);
    void recordPass(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene);

    const Context& context_;
    VkSampleCountFlagBits samples_;
    DescriptorSetLayout frameLayout_;
    DescriptorSetLayout materialLayout_;
    PipelineLayout pipelineLayout_;
    Pipeline opaquePipeline_;
    Pipeline blendPipeline_;
    Pipeline backgroundPipeline_;
    Buffer frameUniforms_;
    VkDeviceSize frameStride_ = 0;
    DescriptorPool descriptorPool_;
    std::array<VkDescriptorSet, kFramesInFlight> frameSets_{};
    std::vector<DrawItem> opaqueDraws_;
    std::vector<DrawItem> blendDraws_;
    void useEnvironment(std::unique_ptr<GpuEnvironment> environment);
    std::unique_ptr<GpuEnvironment> environment_;
    bool panorama_ = false;
    SkyGradient environmentSky_;  // what environment_ was made from, when not a panorama
};

}  // namespace engine
