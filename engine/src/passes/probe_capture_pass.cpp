#include "passes/probe_capture_pass.h"

#include <algorithm>
#include <array>

#include <glm/gtc/matrix_transform.hpp>

#include "base/content_hash.h"
#include "passes/frame_uniforms.h"
#include "passes/pass_uniforms.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/passes/live_scene.h"

namespace engine {
namespace {

// One face's pass, worked out before anything is recorded: its content key
// decides whether it is recorded at all.
struct FacePass {
    View view;
    gpu::FrameUniforms uniforms;
    DrawList draws;
};

FacePass facePass(const FrameInputs& frame, const LiveScene& scene, uint32_t face, const glm::vec3& centre,
                  const DrawPolicy& policy) {
    FacePass pass;
    pass.view.view = cubeFaceView(int(face), centre);
    pass.view.projection = cubeFaceProjection(scene.probeNearPlane());
    pass.view.eye = centre;
    pass.view.forward = cubeFaceBasis(int(face)).direction;
    pass.view.up = -cubeFaceBasis(int(face)).up;
    pass.uniforms =
        frameUniforms(scene.scene(), pass.view, *frame.view, *frame.settings, frame.environment, true);
    pass.draws = buildDrawList(scene.scene(), pass.view.projection * pass.view.view, pass.view.view, policy);
    return pass;
}

// A pass of a directly drawn paraboloid map's hemisphere `layer`: looking
// along +Z (layer 0) or -Z (layer 1, turned half round Y so that the map's
// formula for layer 0 holds in its frame: environment_maps.glsl). Nothing is
// culled: the vertex shader's clip distance, not a frustum, cuts away what
// lies behind.
FacePass hemispherePass(const FrameInputs& frame, const LiveScene& scene, uint32_t layer, const glm::vec3& centre,
                        DrawPolicy policy) {
    FacePass pass;
    const glm::mat4 turn = layer == 0 ? glm::mat4(1.0f) : glm::mat4(glm::mat3(-1, 0, 0, 0, 1, 0, 0, 0, -1));
    pass.view.view = turn * glm::translate(glm::mat4(1.0f), -centre);
    pass.view.eye = centre;
    pass.view.forward = glm::vec3(0.0f, 0.0f, layer == 0 ? 1.0f : -1.0f);
    pass.uniforms =
        frameUniforms(scene.scene(), pass.view, *frame.view, *frame.settings, frame.environment, true);
    pass.uniforms.paraboloidNear = scene.probeNearPlane();
    policy.cull = false;
    // Sorted by depth along the pass's +Z (buildDrawList's view looks along -Z).
    const glm::mat4 sortView = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, -1.0f)) * pass.view.view;
    pass.draws = buildDrawList(scene.scene(), sortView, sortView, policy);
    return pass;
}

// Everything a face's capture depends on: its uniforms (view, lights, the
// environment's light), each draw in its frustum with the instance's
// transform and pose, and which static environment the surfaces in it reflect.
uint64_t contentKey(const FacePass& pass, const LiveScene& scene, const FrameInputs& frame) {
    ContentHash hash;
    hash.add(pass.uniforms);
    hash.add(frame.environmentGeneration);
    for (const std::vector<DrawItem>* items : {&pass.draws.opaque, &pass.draws.mask, &pass.draws.blend})
        for (const DrawItem& item : *items) {
            hash.add(item.primitive);
            hash.add(item.instance);
            const MeshInstance& instance = scene.scene().meshInstances[item.instance];
            hash.add(instance.world);
            for (const glm::mat4& joint : instance.jointMatrices) hash.add(joint);
            for (float weight : instance.morphWeights) hash.add(weight);
        }
    return hash.value();
}

// A probe's sphere or paraboloid map, made from what its owner reflects.
void recordResample(const ResamplePass& resample, VkCommandBuffer cmd, const FrameInputs& frame,
                    const EnvironmentProbe& images) {
    if (images.atlas() && !images.warped())
        resample.record(cmd, *images.atlas(), environmentFrame(frame.settings->environmentMap, frame.view->view));
}

// Both hemispheres of a directly drawn paraboloid map, then its levels.
void recordHemispheres(const PassPipelines& pipelines, VkCommandBuffer cmd, const FrameInputs& frame,
                       LiveScene& scene, uint32_t probe, const EnvironmentProbe& images, const glm::vec3& centre,
                       const DrawPolicy& policy) {
    const EnvironmentAtlas& atlas = *images.atlas();
    atlas.beginDrawing(cmd);
    for (uint32_t layer = 0; layer < 2; ++layer) {
        const FacePass hemisphere = hemispherePass(frame, scene, layer, centre, policy);
        const uint32_t uniforms = PassUniforms::probeFacePass(probe, layer);
        scene.uniforms().write(frame.slot, uniforms, hemisphere.uniforms);
        images.beginFace(cmd);
        ScenePass pass{};
        pass.pipelines = &pipelines;
        pass.color = atlas.layerView(layer);
        pass.resolve = VK_NULL_HANDLE;
        pass.depth = images.depth().view();
        pass.width = pass.height = images.size();
        pass.uniforms = uniforms;
        pass.mirrored = false;  // the map turns the view half round, it does not mirror it
        pass.hemisphere = true;
        pass.probeReflections = false;
        recordScenePass(cmd, frame, pass, hemisphere.draws, scene);
    }
    atlas.finishDrawing(cmd);
}

// The faces in `faces`, drawn into `level` of the probe's cube (0, or a
// coarse capture's), then their chains, prefilter and map. A probe with
// coarse captures is read from its box chain (LiveScene::probeEnvironment):
// its prefilter waits for the full-size captures that follow.
void recordFaces(const PassPipelines& pipelines, const ProbeFilter& filter, const ResamplePass& resample,
                 VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene, uint32_t probe,
                 const EnvironmentProbe& images, const std::array<FacePass, 6>& passes, uint32_t faces,
                 uint32_t level = 0) {
    images.beginCapture(cmd, faces, level);
    for (uint32_t face = 0; face < 6; ++face) {
        if ((faces & (1u << face)) == 0) continue;
        const uint32_t uniforms = PassUniforms::probeFacePass(probe, face);
        scene.uniforms().write(frame.slot, uniforms, passes[face].uniforms);
        images.beginFace(cmd);
        ScenePass pass{};
        pass.pipelines = &pipelines;
        pass.color = images.faceView(int(face), level);
        pass.resolve = VK_NULL_HANDLE;
        pass.depth = images.depth().view();
        pass.width = pass.height = std::max(1u, images.size() >> level);
        pass.uniforms = uniforms;
        pass.mirrored = true;
        pass.probeReflections = false;  // inside a capture, everything reflects the static environment
        recordScenePass(cmd, frame, pass, passes[face].draws, scene);
    }
    images.finishCapture(cmd, faces, level);
    if (images.prefiltered() && level == 0) filter.record(cmd, images, faces);
    recordResample(resample, cmd, frame, images);
}

}  // namespace

ProbeCapturePass::ProbeCapturePass(VkDevice device, VkPipelineLayout layout, const ResamplePass& resample)
    : device_(device), layout_(layout), filter_(device), resample_(resample) {}

const PassPipelines& ProbeCapturePass::pipelines(const LiveScene& scene, EnvironmentMap environmentMap) const {
    const ShadingVariant variant{gpu::kDebugNone, gpu::kTonemapCapture, scene.gpu().deformsInVertexShader(),
                                 int32_t(environmentMap)};
    auto found = pipelines_.find(variant);
    if (found == pipelines_.end())
        found = pipelines_
                    .emplace(variant, createPassPipelines(device_, layout_, kProbeColorFormat, VK_SAMPLE_COUNT_1_BIT,
                                                          variant, environmentMap == EnvironmentMap::Paraboloid))
                    .first;
    addMeshPipelines(found->second, device_, layout_, kProbeColorFormat, VK_SAMPLE_COUNT_1_BIT, variant,
                     scene.gpu().materialVariants());
    return found->second;
}

void ProbeCapturePass::record(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene, uint32_t probe,
                              const EnvironmentProbe& images, const glm::vec3& centre, int owner, DrawPolicy policy,
                              uint32_t faces) const {
    // The owner cannot appear in its own environment map: it would wrap the
    // probe from inside.
    policy.excludedInstance = owner;
    const PassPipelines& scenePipelines = pipelines(scene, frame.settings->environmentMap);
    if (images.warped()) {
        if (faces != 0) recordHemispheres(scenePipelines, cmd, frame, scene, probe, images, centre, policy);
        return;
    }
    std::array<FacePass, 6> passes;
    for (uint32_t face = 0; face < 6; ++face)
        if ((faces & (1u << face)) != 0) passes[face] = facePass(frame, scene, face, centre, policy);
    recordFaces(scenePipelines, filter_, resample_, cmd, frame, scene, probe, images, passes, faces);
}

std::vector<ProbeFace> ProbeCapturePass::recordScheduled(VkCommandBuffer cmd, const FrameInputs& frame,
                                                         LiveScene& scene, ProbeUpdate update,
                                                         uint32_t faceBudget) const {
    const uint32_t probes = scene.probeCount();
    uint32_t warped = 0;
    // Captures under Once are never taken again: full size. A scene's probes
    // are all alike, and so are the levels they can capture at.
    uint32_t level = update == ProbeUpdate::Once ? 0 : frame.settings->probeCaptureLevel;
    for (uint32_t probe = 0; probe < probes; ++probe) {
        if (scene.probe(probe).warped()) warped |= 1u << probe;
        level = std::min(level, scene.probe(probe).coarsestCaptureLevel());
    }
    std::vector<std::array<FacePass, 6>> passes(probes);
    std::vector<FaceKeys> keys(probes);
    for (uint32_t probe = 0; probe < probes; ++probe) {
        DrawPolicy policy;
        policy.excludedInstance = scene.probeOwner(probe);
        // Only coarse captures draw levels of detail: every one of them is
        // taken again at full size (and exact) before a still frame. So the
        // content keys need not say which levels a face drew.
        if (level > 0)
            policy.detail = detailLimit(frame.settings->levelOfDetailPixels, cubeFaceProjection(scene.probeNearPlane()),
                                        std::max(1u, scene.probe(probe).size() >> level));
        const glm::vec3 centre = scene.probeCentre(probe);
        for (uint32_t face = 0; face < 6; ++face) {
            passes[probe][face] = facePass(frame, scene, face, centre, policy);
            keys[probe][face] = contentKey(passes[probe][face], scene, frame);
        }
    }
    const std::vector<ProbeFace> chosen = scene.probeSchedule().next(keys, update, faceBudget, warped, level);
    for (uint32_t probe = 0; probe < probes; ++probe) {
        uint32_t faces = 0;
        for (const ProbeFace& face : chosen)
            if (face.probe == probe) faces |= 1u << face.face;
        if (faces == 0) {
            // A sphere map follows the camera, even where nothing it shows changed.
            const EnvironmentAtlas* atlas = scene.probe(probe).atlas();
            if (atlas && atlas->followsCamera()) recordResample(resample_, cmd, frame, scene.probe(probe));
            continue;
        }
        // A directly drawn paraboloid map is drawn whole (the schedule
        // chose all six faces of the cube it stands for).
        const PassPipelines& scenePipelines = pipelines(scene, frame.settings->environmentMap);
        if (scene.probe(probe).warped()) {
            DrawPolicy policy;
            policy.excludedInstance = scene.probeOwner(probe);
            recordHemispheres(scenePipelines, cmd, frame, scene, probe, scene.probe(probe), scene.probeCentre(probe),
                              policy);
        } else {
            recordFaces(scenePipelines, filter_, resample_, cmd, frame, scene, probe, scene.probe(probe), passes[probe],
                        faces, level);
        }
    }
    return chosen;
}

}  // namespace engine
