#pragma once
// One dynamic-rendering pass of the scene, as the probe captures and the main
// pass both record it: a draw list's opaque and masked surfaces, then the
// background at the far plane where they left pixels uncovered, then the
// blended surfaces; each surface reflects its probe or the static environment.

#include <cstdint>
#include <map>

#include <vulkan/vulkan.h>

#include "passes/frame_uniforms.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/render_settings.h"
#include "reflect/vulkan/resources.h"
#include "scene/draw_list.h"
#include "upload/material_model.h"

namespace engine {

class LiveScene;

// A pass's pipelines: the background's (and its hemispheres' for paraboloid maps), and
// per material variant its mesh pipeline.
struct PassPipelines {
    std::map<MaterialVariant, Pipeline> mesh;
    std::map<MaterialVariant, Pipeline> deformedMesh;  // where the variant deforms vertices: for deformed instances
    Pipeline background;
    Pipeline hemisphereBackground;  // with `hemispheres`: for paraboloid maps' hemispheres
};
// With the background's pipeline (and with `hemispheres`, for probe captures
// that may draw paraboloid hemispheres, theirs) and no material's.
PassPipelines createPassPipelines(VkDevice device, VkPipelineLayout layout, VkFormat colorFormat,
                                  VkSampleCountFlagBits samples, const ShadingVariant& variant,
                                  bool hemispheres = false);
// Adds the mesh pipelines of those of `materials` that `pipelines` lacks.
void addMeshPipelines(PassPipelines& pipelines, VkDevice device, VkPipelineLayout layout, VkFormat colorFormat,
                      VkSampleCountFlagBits samples, const ShadingVariant& variant,
                      const std::vector<MaterialVariant>& materials);

// What every pass of one frame shares.
struct FrameInputs {
    VkPipelineLayout layout;
    uint32_t slot;  // the frame slot whose uniforms the passes write
    const View* view;  // the main camera
    const RenderSettings* settings;
    VkDescriptorSet staticEnvironment;
    uint64_t environmentGeneration;  // changes whenever the static environment does
    EnvironmentLight environment;
};

struct ScenePass {
    const PassPipelines* pipelines;
    VkImageView color;
    VkImageView resolve;  // VK_NULL_HANDLE without multisampling
    VkImageView depth;
    uint32_t width, height;
    uint32_t uniforms;      // the pass's PassUniforms
    bool mirrored;          // cube faces: the projection flips the winding
    bool probeReflections;  // owners reflect their probes (else everything the static environment)
    bool hemisphere;        // a paraboloid map's hemisphere (FrameUniforms::paraboloidNear above 0)
};

// Begins dynamic rendering into `color` and the reversed depth buffer
// `depth`, cleared to the far plane (0), with the viewport and scissor
// covering width x height.
void beginDepthTestedRendering(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& color, VkImageView depth,
                               uint32_t width, uint32_t height);

void recordScenePass(VkCommandBuffer cmd, const FrameInputs& frame, const ScenePass& pass, const DrawList& draws,
                     const LiveScene& scene);

}  // namespace engine
