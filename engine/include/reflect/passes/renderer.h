#pragma once
// The forward renderer: what every scene shares (the pipelines, the static
// environment, the GPU timer) and the recording of one frame into an
// offscreen target: first the deformation of skinned and morphed instances,
// then the live environment probes of the scene (six passes each, into cube
// maps), then the main pass (opaque and masked
// surfaces front to back, the background where they left pixels uncovered,
// then blended surfaces back to front), where each probe's
// owner reflects its probe's capture and every other surface the static
// environment; then, for targets with a post filter, the post pass (FXAA,
// or supersampling's downsample).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include <vulkan/vulkan.h>

#include "reflect/environment/environment_map.h"
#include "reflect/passes/render_target.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/render_settings.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class GpuTimer;
class LiveScene;
class MainPass;
class PostAaPass;
class ProbeCapturePass;
class ResamplePass;
class RenderTarget;
class StaticEnvironment;
struct FrameInputs;

// The post pass that the targets to come will need, for warmUp: their
// filter and size (lavapipe specialises shaders on whether the sides of the
// images they read are powers of two).
struct PostWarmUp {
    PostFilter filter = PostFilter::None;
    uint32_t width = 8, height = 8;
    uint32_t supersampling = 1;
    bool upscale = false;  // also the dynamic-resolution upscale (FXAA targets)
};

// GPU time of one frame, split into the deformation of skinned and morphed
// instances, the probe updates, the main pass and the post pass (0 without
// a post filter).
struct FrameTimings {
    uint32_t posedPrimitives = 0;  // primitives posed in that frame (by the pass, or as drawn)
    uint32_t probeFaces = 0;       // probe faces captured in that frame
    double deformMs = 0.0;
    double probeMs = 0.0;
    double mainMs = 0.0;
    double postMs = 0.0;
};

class Renderer {
public:
    static constexpr uint32_t kFramesInFlight = 2;

    Renderer(const Context& context, VkSampleCountFlagBits samples);
    ~Renderer();  // once the device no longer uses what it made

    // The environment (background, reflections, ambient light) becomes this
    // equirectangular panorama instead of RenderSettings::sky's gradient.
    void setPanorama(const RadianceImage& panorama, uint32_t cubeSize = 256);

    // lavapipe compiles shaders at their first draw, specialised for the
    // textures and samplers bound: draw every material once into tiny
    // targets (and through a tiny probe, when the scene has probes and
    // `settings` turn reflections on) so that the first real frame with
    // `settings` pays nothing; and the post pass that `post` describes.
    // Waits for the device.
    void warmUp(LiveScene& scene, const RenderSettings& settings = {}, const PostWarmUp& post = {});

    // Records one frame into `target`; frameSlot (< kFramesInFlight) picks the
    // scene's uniforms. Once per slot per submission, and only when the
    // slot's last frame, and so every earlier one, has completed. On return
    // the target's colour image is in TRANSFER_SRC_OPTIMAL. The target has
    // the renderer's sample count.
    void record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, LiveScene& scene,
                const View& view, const RenderSettings& settings);

    // The GPU times of the frame last recorded in `frameSlot`, once it has
    // completed; none where the device has no timestamps.
    std::optional<FrameTimings> timings(uint32_t frameSlot) const;

    // Level 0 of the static environment; waits for the device to be idle.
    CubeFaces readEnvironment() const;

private:
    FrameInputs frameInputs(uint32_t slot, const View& view, const RenderSettings& settings) const;
    const ProbeCapturePass& probePass();
    const PostAaPass& postPass();
    const ResamplePass& resamplePass();

    const Context& context_;
    VkSampleCountFlagBits samples_;
    DescriptorSetLayout frameLayout_;
    DescriptorSetLayout materialLayout_;
    DescriptorSetLayout environmentLayout_;
    DescriptorSetLayout deformLayout_;  // of set kDeformSet, bound by draws that deform in the vertex shader
    PipelineLayout pipelineLayout_;
    std::unique_ptr<MainPass> mainPass_;
    std::unique_ptr<ProbeCapturePass> probePass_;  // made for the first scene with probes
    std::unique_ptr<PostAaPass> postPass_;         // made for the first target with a post filter
    std::unique_ptr<ResamplePass> resamplePass_;   // made for the first sphere or paraboloid map
    std::unique_ptr<StaticEnvironment> environment_;
    std::unique_ptr<GpuTimer> timer_;
    std::array<uint32_t, kFramesInFlight> probeFacesInSlot_{};
    std::array<uint32_t, kFramesInFlight> posedInSlot_{};
};

}  // namespace engine
