#include "passes/probe_capture_pass.h"

#include <algorithm>

#include "passes/pass_uniforms.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/passes/live_scene.h"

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

ProbeCapturePass::ProbeCapturePass(VkDevice device, VkPipelineLayout layout)
    : pipelines_(createPassPipelines(device, layout, kProbeColorFormat, VK_SAMPLE_COUNT_1_BIT,
                                     ShadingVariant{gpu::kDebugNone, gpu::kTonemapCapture})) {}

void ProbeCapturePass::record(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene, uint32_t probe,
                              const EnvironmentProbe& images, const glm::vec3& centre, int owner,
                              DrawPolicy policy) const {
    const float znear = probeNearPlane(scene.scene().bounds);
    // The owner cannot appear in its own environment map: it would wrap the
    // probe from inside.
    policy.excludedInstance = owner;
    images.beginCapture(cmd);
    for (uint32_t face = 0; face < 6; ++face) {
        View faceView;
        faceView.view = cubeFaceView(int(face), centre);
        faceView.projection = cubeFaceProjection(znear);
        faceView.eye = centre;
        faceView.forward = cubeFaceBasis(int(face)).direction;
        faceView.up = -cubeFaceBasis(int(face)).up;
        const uint32_t uniforms = PassUniforms::probeFacePass(probe, face);
        scene.uniforms().write(frame.slot, uniforms,
                               frameUniforms(scene.scene(), faceView, *frame.view, *frame.settings, frame.environment,
                                             true));
        const DrawList draws =
            buildDrawList(scene.scene(), faceView.projection * faceView.view, faceView.view, policy);
        images.beginFace(cmd);
        ScenePass pass{};
        pass.pipelines = &pipelines_;
        pass.color = images.faceView(int(face));
        pass.resolve = VK_NULL_HANDLE;
        pass.depth = images.depth().view();
        pass.width = pass.height = images.size();
        pass.uniforms = uniforms;
        pass.mirrored = true;
        pass.probeReflections = false;  // inside a capture, everything reflects the static environment
        recordScenePass(cmd, frame, pass, draws, scene);
    }
    images.finishCapture(cmd);
}

void ProbeCapturePass::recordAll(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene) const {
    for (uint32_t i = 0; i < scene.probeCount(); ++i)
        record(cmd, frame, scene, i, scene.probe(i), scene.probeCentre(i), scene.probeOwner(i), DrawPolicy{});
}

}  // namespace engine
