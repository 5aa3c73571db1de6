#pragma once
// The probe captures: each live probe's six cube faces, rendered from its
// centre without its owner, in scene-linear radiance, then its mip chain.

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "passes/scene_pass.h"

namespace engine {

class EnvironmentProbe;
class LiveScene;

class ProbeCapturePass {
public:
    ProbeCapturePass(VkDevice device, VkPipelineLayout layout);

    // Into `images`, from `centre`, leaving out mesh instance `owner` (-1:
    // none), with the uniforms of probe `probe`'s faces.
    void record(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene, uint32_t probe,
                const EnvironmentProbe& images, const glm::vec3& centre, int owner, DrawPolicy policy) const;
    // Every probe of the scene, into its own images.
    void recordAll(VkCommandBuffer cmd, const FrameInputs& frame, LiveScene& scene) const;

private:
    PassPipelines pipelines_;
};

}  // namespace engine
