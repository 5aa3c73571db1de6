#pragma once
// The probe captures: a live probe's cube faces, rendered from its centre
// without its owner, in scene-linear radiance, then their mip chains (box
// filtered, then with GGX levels prefiltered from those); each
// frame the faces the scene's ProbeSchedule picks (under OnChange, those
// whose key of everything their capture depends on changed).

#include <cstdint>
#include <map>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "passes/environment_atlas.h"
#include "passes/probe_filter.h"
#include "passes/scene_pass.h"
#include "reflect/scene/probe_schedule.h"

namespace engine {

class EnvironmentProbe;
class LiveScene;

class ProbeCapturePass {
public:
    // `resample` makes the probes' sphere or paraboloid maps, and must outlive it.
    ProbeCapturePass(VkDevice device, VkPipelineLayout layout, const ResamplePass& resample);

    // Faces `faces` (EnvironmentProbe::kAllFaces: all six) into `images`,
    // from `centre`, leaving out mesh instance `owner` (-1: none), with the
    // uniforms of probe `probe`'s faces.
    void record(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene, uint32_t probe,
                const EnvironmentProbe& images, const glm::vec3& centre, int owner, DrawPolicy policy,
                uint32_t faces) const;
    // The faces of the scene's probes that its schedule picks for this frame
    // (ProbeSchedule::next) under `update` and `faceBudget`; returns them.
    std::vector<ProbeFace> recordScheduled(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene,
                                           ProbeUpdate update, uint32_t faceBudget) const;

private:
    // Per way of storing environments, made at first use; a scene's
    // material variants are added to them as it first draws.
    const PassPipelines& pipelines(const LiveScene& scene, EnvironmentMap environmentMap) const;

    VkDevice device_;
    VkPipelineLayout layout_;
    mutable std::map<ShadingVariant, PassPipelines> pipelines_;
    ProbeFilter filter_;
    const ResamplePass& resample_;
};

}  // namespace engine
