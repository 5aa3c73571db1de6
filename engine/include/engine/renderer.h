#pragma once
// The forward renderer: pipelines made once, per-pass uniforms, and the
// recording of one frame into an offscreen target: first the live
// environment probes (six passes each, into cube maps), then the main pass
// (background, opaque and masked surfaces, then blended surfaces back to
// front), where each probe's owner reflects its probe's capture and every
// other surface the static environment.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/camera.h"
#include "engine/environment_map.h"
#include "engine/environment_probe.h"
#include "engine/gpu_environment.h"
#include "engine/probe_sites.h"
#include "engine/render_settings.h"
#include "engine/resources.h"
#include "engine/scene.h"

namespace engine {

class Context;
class GpuScene;
class GpuTimer;
class RenderTarget;
class EnvironmentBinding;

// GPU time of one frame, split into the probe updates and the main pass.
struct FrameTimings {
    uint32_t probes = 0;  // probes updated in that frame
    double probeMs = 0.0;
    double mainMs = 0.0;
};

class Renderer {
public:
    static constexpr uint32_t kFramesInFlight = 2;
    // Punctual lights shaded per frame; a scene's further lights are ignored.
    static constexpr uint32_t kMaxLights = 8;

    Renderer(const Context& context, VkSampleCountFlagBits samples);
    ~Renderer();

    VkDescriptorSetLayout materialSetLayout() const { return materialLayout_.get(); }

    // The environment (background, reflections, ambient light) becomes this
    // equirectangular panorama instead of RenderSettings::sky's gradient.
    void setPanorama(const RadianceImage& panorama, uint32_t cubeSize = 256);

    // Chooses the scene's probes (chooseProbeSites) and makes their images;
    // waits for the device to be idle. Throws Error for bad options. Returns
    // how many probes the scene wanted beyond kMaxProbes (left without).
    size_t setProbes(const GpuScene& scene, const ProbeOptions& options);
    uint32_t probeCount() const { return uint32_t(probes_.size()); }
    uint32_t probeSize() const { return probeOptions_.size; }

    // lavapipe compiles shaders at their first draw, specialised for the
    // textures and samplers bound: draw every material once into tiny
    // targets (and through a tiny probe, when the scene has probes) so that
    // the first real frame pays nothing.
    void warmUp(const GpuScene& scene);

    // Records one frame into `target`; frameSlot (< kFramesInFlight) picks the
    // uniforms, which must not be in use by the GPU. On return the target's
    // colour image is in TRANSFER_SRC_OPTIMAL.
    void record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene,
                const View& view, const RenderSettings& settings);

    // The GPU times of the frame last recorded in `frameSlot`, once it has
    // completed; none where the device has no timestamps.
    std::optional<FrameTimings> timings(uint32_t frameSlot) const;

    // Level 0 of a probe's last capture, or of the static environment; both
    // wait for the device to be idle.
    CubeFaces readProbe(uint32_t probe) const;
    CubeFaces readEnvironment() const;

private:
    struct DrawItem {
        const Primitive* primitive;
        uint32_t instance;  // into Scene::meshInstances
        float depth;        // view-space distance, for sorting blended surfaces
    };
    struct PipelineSet {
        Pipeline opaque;
        Pipeline blend;
        Pipeline background;
    };
    // One dynamic-rendering pass of the scene.
    struct Pass {
        const PipelineSet* pipelines;
        VkImageView color;
        VkImageView resolve;  // VK_NULL_HANDLE without multisampling
        VkImageView depth;
        uint32_t width, height;
        uint32_t uniforms;     // which of the slot's FrameUniforms
        bool mirrored;         // cube faces: the projection flips the winding
        bool probeReflections; // owners reflect their probes (the main pass with reflections on)
    };
    void createLayouts();
    PipelineSet createPipelines(VkFormat colorFormat, VkSampleCountFlagBits samples) const;
    void allocateFrameUniforms(uint32_t passesPerSlot);
    void ensureEnvironment(const RenderSettings& settings);
    void useEnvironment(std::unique_ptr<GpuEnvironment> environment);
    void writeFrameUniforms(uint32_t frameSlot, uint32_t pass, const GpuScene& scene, const View& view,
                            const View& lightingView, const RenderSettings& settings, bool capture);
    void collectDraws(const GpuScene& scene, const glm::mat4& viewProjection, const glm::mat4& view,
                      int excludedInstance);
    void recordDraws(VkCommandBuffer cmd, uint32_t frameSlot, const GpuScene& scene, const Pass& pass);
    void recordRendering(VkCommandBuffer cmd, uint32_t frameSlot, const GpuScene& scene, const Pass& pass);
    void recordMainPass(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, const GpuScene& scene,
                        bool probeReflections);
    // Probes were made for this very scene (by setProbes), and there are some.
    bool hasProbesFor(const GpuScene& scene) const { return !probes_.empty() && probeScene_ == &scene; }
    void recordProbeUpdate(VkCommandBuffer cmd, uint32_t frameSlot, const EnvironmentProbe& probe,
                           const glm::vec3& centre, int owner, uint32_t firstPass, const GpuScene& scene,
                           const View& view, const RenderSettings& settings);

    const Context& context_;
    VkSampleCountFlagBits samples_;
    DescriptorSetLayout frameLayout_;
    DescriptorSetLayout materialLayout_;
    DescriptorSetLayout environmentLayout_;
    PipelineLayout pipelineLayout_;
    PipelineSet mainPipelines_;
    PipelineSet probePipelines_;  // made with the first probe
    Buffer frameUniforms_;
    VkDeviceSize frameStride_ = 0;
    uint32_t passesPerSlot_ = 0;
    DescriptorPool descriptorPool_;
    VkDescriptorSet frameSet_ = VK_NULL_HANDLE;
    std::unique_ptr<GpuTimer> timer_;
    std::array<uint32_t, kFramesInFlight> probesInSlot_{};

    std::vector<DrawItem> opaqueDraws_;
    std::vector<DrawItem> blendDraws_;
    bool warming_ = false;  // collectDraws keeps one unculled primitive per material

    std::unique_ptr<GpuEnvironment> environment_;
    std::unique_ptr<EnvironmentBinding> environmentBinding_;
    bool panorama_ = false;
    SkyGradient environmentSky_;  // what environment_ was made from, when not a panorama
    float environmentScale_ = 1.0f;  // on the static environment's radiance, this frame

    ProbeOptions probeOptions_;
    std::vector<ProbeSite> sites_;
    std::vector<std::unique_ptr<EnvironmentProbe>> probes_;
    std::vector<std::unique_ptr<EnvironmentBinding>> probeBindings_;
    std::vector<int> probeOfInstance_;  // per mesh instance: its probe, or -1
    const GpuScene* probeScene_ = nullptr;  // the scene setProbes chose them in
};

}  // namespace engine
