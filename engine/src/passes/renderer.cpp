#include "reflect/passes/renderer.h"

#include <string>

#include "passes/deform_pass.h"
#include "passes/environment_atlas.h"
#include "passes/environment_binding.h"
#include "passes/main_pass.h"
#include "passes/pass_uniforms.h"
#include "passes/post_aa_pass.h"
#include "passes/probe_capture_pass.h"
#include "passes/static_environment.h"
#include "reflect/base/error.h"
#include "reflect/output/cube_readback.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"
#include "upload/material_model.h"
#include "vulkan/gpu_timer.h"

namespace engine {
namespace {

// Timestamps: frame start, deformation done, probes done, main pass done,
// post pass done.
constexpr uint32_t kTimerMarks = 5;

// The pipelines read environments as the settings say; the probes' images
// were made as their options said.
void requireMatchingMaps(const LiveScene& scene, const RenderSettings& settings) {
    if (settings.reflections && scene.probeCount() > 0 && settings.environmentMap != scene.probeEnvironmentMap())
        throw Error("the scene's probes store their environment otherwise than the settings read it");
}

}  // namespace

Renderer::Renderer(const Context& context, VkSampleCountFlagBits samples)
    : context_(context),
      samples_(samples),
      frameLayout_(createFrameSetLayout(context.device())),
      materialLayout_(createMaterialSetLayout(context.device())),
      environmentLayout_(createEnvironmentSetLayout(context.device())),
      deformLayout_(createDeformDrawSetLayout(context.device())) {
    static_assert(gpu::kFrameSet == 0 && gpu::kMaterialSet == 1 && gpu::kEnvironmentSet == 2 && gpu::kDeformSet == 3);
    const std::array<VkDescriptorSetLayout, 4> setLayouts = {frameLayout_.get(), materialLayout_.get(),
                                                             environmentLayout_.get(), deformLayout_.get()};
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof(gpu::DrawConstants)};
    pipelineLayout_ = createPipelineLayout(context.device(), setLayouts, {&push, 1});
    mainPass_ = std::make_unique<MainPass>(context.device(), pipelineLayout_.get(), kColorFormat, samples_);
    environment_ = std::make_unique<StaticEnvironment>(context, kFramesInFlight);
    timer_ = std::make_unique<GpuTimer>(context, kFramesInFlight, kTimerMarks);
}

Renderer::~Renderer() = default;

void Renderer::setPanorama(const RadianceImage& panorama, uint32_t cubeSize) {
    environment_->setPanorama(panorama, cubeSize);
}

FrameInputs Renderer::frameInputs(uint32_t slot, const View& view, const RenderSettings& settings) const {
    return {pipelineLayout_.get(), slot, &view, &settings, environment_->set(), environment_->generation(),
            environment_->light()};
}

const ProbeCapturePass& Renderer::probePass() {
    if (!probePass_)
        probePass_ = std::make_unique<ProbeCapturePass>(context_.device(), pipelineLayout_.get(), resamplePass());
    return *probePass_;
}

const ResamplePass& Renderer::resamplePass() {
    if (!resamplePass_) resamplePass_ = std::make_unique<ResamplePass>(context_.device());
    return *resamplePass_;
}

const PostAaPass& Renderer::postPass() {
    if (!postPass_) postPass_ = std::make_unique<PostAaPass>(context_, kFramesInFlight);
    return *postPass_;
}

void Renderer::warmUp(LiveScene& scene, const RenderSettings& settings, const PostWarmUp& post) {
    requireMatchingMaps(scene, settings);
    // A tiny target whose sides are powers of two where the real ones are.
    auto side = [](uint32_t real) { return (real & (real - 1)) == 0 ? 8u : 6u; };
    RenderTarget target(context_, side(post.width), side(post.height), samples_, post.filter, post.supersampling);
    const PostAaPass* postAa = post.filter != PostFilter::None ? &postPass() : nullptr;
    const View view = viewFramingBounds(scene.scene().bounds, 0.8f, 1.0f);
    environment_->prepare(settings);
    const FrameInputs frame = frameInputs(0, view, settings);
    DrawPolicy policy;
    policy.cull = false;
    policy.onePerMaterial = true;
    // Probe owners reflect their probes: through pipelines of their own, or
    // through their materials' bound to the probe's images, which lavapipe
    // compiles for again where those differ in shape from the static cube's.
    if (settings.reflections)
        for (uint32_t p = 0; p < scene.probeCount(); ++p) policy.keptApart.push_back(scene.probeOwner(p));
    // A tiny probe goes through the probe pipelines, the mip blits and the prefilter.
    std::unique_ptr<EnvironmentProbe> probe;
    if (settings.reflections && scene.probeCount() > 0)
        probe = std::make_unique<EnvironmentProbe>(context_, 8, scene.probeMipFilter(), 1.0f, scene.probeEnvironmentMap(),
                                                   scene.probeParaboloidCapture());
    const ProbeCapturePass* probes = probe ? &probePass() : nullptr;
    // Recording makes a pass's pipelines, on every core; lavapipe then
    // compiles their shaders on its queue's thread as it first runs each
    // draw. In two submissions, the probes' shaders compile while the main
    // pass's pipelines are being made.
    OneShotCommands probeCommands(context_);
    OneShotCommands mainCommands(context_);
    probeCommands.submit([&](VkCommandBuffer cmd) {
        if (DeformPass* deform = scene.deformPass()) deform->record(cmd, 0, scene.gpu());
        environment_->recordResample(cmd, resamplePass(), environmentFrame(settings.environmentMap, view.view));
        if (probes) probes->record(cmd, frame, scene, 0, *probe, view.eye, -1, policy, EnvironmentProbe::kAllFaces);
    });
    // The passes' own barriers order the two, as in one command buffer: on
    // one queue a barrier reaches the submissions after its own.
    mainCommands.submit([&](VkCommandBuffer cmd) {
        mainPass_->record(cmd, frame, target, scene, probe != nullptr, policy);
        if (postAa) postAa->record(cmd, 0, target, target.drawnExtent(settings.resolutionScale));
        // Another slot's descriptor set: slot 0's is bound in this command buffer.
        static_assert(kFramesInFlight >= 2);
        if (postAa && post.upscale && post.filter == PostFilter::Fxaa)
            postAa->record(cmd, 1, target, target.drawnExtent(0.5f));
    });
    mainCommands.wait();
    probeCommands.wait();
}

void Renderer::record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, LiveScene& scene,
                      const View& view, const RenderSettings& settings) {
    if (frameSlot >= kFramesInFlight) throw Error("frame slot " + std::to_string(frameSlot) + " does not exist");
    requireMatchingMaps(scene, settings);
    environment_->releaseUnused(frameSlot);
    environment_->prepare(settings);
    const FrameInputs frame = frameInputs(frameSlot, view, settings);
    timer_->reset(cmd, frameSlot);
    timer_->mark(cmd, frameSlot, 0);
    DeformPass* deform = scene.deformPass();
    posedInSlot_[frameSlot] = deform ? deform->record(cmd, frameSlot, scene.gpu()) : 0;
    timer_->mark(cmd, frameSlot, 1);
    environment_->recordResample(cmd, resamplePass(), environmentFrame(settings.environmentMap, view.view));
    const bool liveProbes = settings.reflections && scene.probeCount() > 0;
    probeFacesInSlot_[frameSlot] = 0;
    if (liveProbes)
        probeFacesInSlot_[frameSlot] =
            uint32_t(probePass().recordScheduled(cmd, frame, scene, settings.probeUpdate, settings.probeFacesPerFrame).size());
    timer_->mark(cmd, frameSlot, 2);
    mainPass_->record(cmd, frame, target, scene, liveProbes, DrawPolicy{});
    timer_->mark(cmd, frameSlot, 3);
    if (target.postFilter() != PostFilter::None)
        postPass().record(cmd, frameSlot, target, target.drawnExtent(settings.resolutionScale));
    timer_->mark(cmd, frameSlot, 4);
}

std::optional<FrameTimings> Renderer::timings(uint32_t frameSlot) const {
    std::optional<std::vector<double>> ms = timer_->intervals(frameSlot);
    if (!ms) return std::nullopt;
    return FrameTimings{posedInSlot_[frameSlot], probeFacesInSlot_[frameSlot], (*ms)[0], (*ms)[1], (*ms)[2], (*ms)[3]};
}

CubeFaces Renderer::readEnvironment() const {
    if (!environment_->ready()) throw Error("the static environment is made with the first frame or panorama");
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    return readCubeFaces(context_, environment_->environment().image());
}

}  // namespace engine
