// Renderer: live environment probes, and warming every pipeline up.

#include <algorithm>

#include "engine/commands.h"
#include "engine/context.h"
#include "engine/cube_readback.h"
#include "engine/error.h"
#include "engine/gpu_scene.h"
#include "engine/render_target.h"
#include "engine/renderer.h"
#include "gpu/environment_binding.h"
#include "engine/vk_check.h"

namespace engine {
namespace {

// Near enough that neighbours of the probe's owner are not clipped even in a
// large scene; reversed float depth with an infinite far plane stays precise
// over far larger ratios than this.
float probeNearPlane(const Bounds& sceneBounds) {
    const float diagonal = sceneBounds.empty() ? 1.0f : glm::length(sceneBounds.max - sceneBounds.min);
    return std::max(1e-6f, 1e-5f * diagonal);
}

}  // namespace

size_t Renderer::setProbes(const GpuScene& gpuScene, const ProbeOptions& options) {
    const Scene& scene = gpuScene.scene();
    size_t left = 0;
    std::vector<ProbeSite> sites = chooseProbeSites(scene, options, &left);
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    // Everything new is made before anything old goes, so that a failure
    // (out of memory, say) leaves the renderer as it was.
    if (!sites.empty() && !probePipelines_.opaque.get())
        probePipelines_ = createPipelines(kProbeColorFormat, VK_SAMPLE_COUNT_1_BIT);
    std::vector<std::unique_ptr<EnvironmentProbe>> probes;
    std::vector<std::unique_ptr<EnvironmentBinding>> bindings;
    std::vector<int> probeOfInstance(scene.meshInstances.size(), -1);
    for (size_t i = 0; i < sites.size(); ++i) {
        probes.push_back(std::make_unique<EnvironmentProbe>(context_, options.size));
        bindings.push_back(std::make_unique<EnvironmentBinding>(context_, environmentLayout_.get()));
        bindings.back()->bind(context_.device(), probes.back()->cube().view(), probes.back()->sampler());
        probeOfInstance[sites[i].instance] = int(i);
    }
    // The main pass, then six faces per probe.
    allocateFrameUniforms(1 + 6 * uint32_t(sites.size()));
    probes_ = std::move(probes);
    probeBindings_ = std::move(bindings);
    probeOfInstance_ = std::move(probeOfInstance);
    sites_ = std::move(sites);
    probeOptions_ = options;
    probeScene_ = &gpuScene;
    return left;
}

void Renderer::recordProbeUpdate(VkCommandBuffer cmd, uint32_t frameSlot, const EnvironmentProbe& probe,
                                 const glm::vec3& centre, int owner, uint32_t firstPass, const GpuScene& scene,
                                 const View& view, const RenderSettings& settings) {
    const float znear = probeNearPlane(scene.scene().bounds);
    probe.beginCapture(cmd);
    for (int face = 0; face < 6; ++face) {
        View faceView;
        faceView.view = cubeFaceView(face, centre);
        faceView.projection = cubeFaceProjection(znear);
        faceView.eye = centre;
        faceView.forward = cubeFaceBasis(face).direction;
        faceView.up = -cubeFaceBasis(face).up;
        const uint32_t uniforms = firstPass + uint32_t(face);
        writeFrameUniforms(frameSlot, uniforms, scene, faceView, view, settings, true);
        // The owner cannot appear in its own environment map: it would wrap
        // the probe from inside.
        collectDraws(scene, faceView.projection * faceView.view, faceView.view, owner);
        probe.beginFace(cmd);
        Pass pass{};
        pass.pipelines = &probePipelines_;
        pass.color = probe.faceView(face);
        pass.resolve = VK_NULL_HANDLE;
        pass.depth = probe.depth().view();
        pass.width = pass.height = probe.size();
        pass.uniforms = uniforms;
        pass.mirrored = true;
        pass.probeReflections = false;  // inside a capture, everything reflects the static environment
        recordRendering(cmd, frameSlot, scene, pass);
    }
    probe.finishCapture(cmd);
}

CubeFaces Renderer::readProbe(uint32_t probe) const {
    if (probe >= probes_.size()) throw Error("probe " + std::to_string(probe) + " does not exist");
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    return readCubeFaces(context_, probes_[probe]->cube());
}

void Renderer::warmUp(const GpuScene& scene) {
    RenderTarget target(context_, 8, 8, samples_);
    const View view = viewFramingBounds(scene.scene().bounds, 0.8f, 1.0f);
    const RenderSettings settings;
    ensureEnvironment(settings);
    // A tiny probe goes through the probe pipelines and the mip blits.
    const bool probes = hasProbesFor(scene);
    std::unique_ptr<EnvironmentProbe> probe;
    if (probes) probe = std::make_unique<EnvironmentProbe>(context_, 8);
    // Until the end of this scope, even when recording throws.
    struct Warming {
        bool& flag;
        explicit Warming(bool& f) : flag(f) { flag = true; }
        ~Warming() { flag = false; }
    } warming(warming_);
    OneShotCommands commands(context_);
    commands.run([&](VkCommandBuffer cmd) {
        if (probe) recordProbeUpdate(cmd, 0, *probe, view.eye, -1, 1, scene, view, settings);
        writeFrameUniforms(0, 0, scene, view, view, settings, false);
        collectDraws(scene, view.projection * view.view, view.view, -1);
        recordMainPass(cmd, 0, target, scene, probes);
    });
}

}  // namespace engine
