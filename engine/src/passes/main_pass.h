#pragma once
// The main pass: the scene from the camera into a render target, multisampled
// when the target is, resolved, and left ready to be read back or blitted
// (or post-filtered). Its pipelines are specialised for the debug view,
// display transform and environment maps of the settings, made the first
// time a combination is drawn, and for each material variant of the scenes
// drawn (and, with reflections on, its probe owners' variants), added as a
// scene first draws.

#include <map>

#include <vulkan/vulkan.h>

#include "passes/scene_pass.h"

namespace engine {

class LiveScene;
class RenderTarget;

class MainPass {
public:
    MainPass(VkDevice device, VkPipelineLayout layout, VkFormat colorFormat, VkSampleCountFlagBits samples);

    // On return the target's colour image is in TRANSFER_SRC_OPTIMAL; with a
    // post filter, its scene image is in SHADER_READ_ONLY_OPTIMAL instead.
    void record(VkCommandBuffer cmd, const FrameInputs& frame, const RenderTarget& target, LiveScene& scene,
                bool probeReflections, const DrawPolicy& policy);

private:
    const PassPipelines& pipelines(const RenderSettings& settings, const LiveScene& scene);

    VkDevice device_;
    VkPipelineLayout layout_;
    VkFormat colorFormat_;
    VkSampleCountFlagBits samples_;
    std::map<ShadingVariant, PassPipelines> pipelines_;
};

}  // namespace engine
