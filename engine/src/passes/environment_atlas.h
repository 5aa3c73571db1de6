#pragma once
// Sphere and dual-paraboloid maps (RenderSettings::environmentMap): a cube
// map resampled, level by level, into a 2D array of one layer (a sphere map,
// twice the cube's size, centred on the main camera's view axis) or two (a
// paraboloid per hemisphere, the cube's size), on the GPU
// (shaders/environment_resample.comp). The cube is still made and filtered
// as before; the main pass reads the map instead.

#include <cstdint>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

#include "passes/level_targets.h"
#include "reflect/scene/render_settings.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

// The frame a map of `kind` is stored in (FrameUniforms::environmentFrame),
// for a main camera of view matrix `view`.
glm::mat4 environmentFrame(EnvironmentMap kind, const glm::mat4& view);

class ResamplePass;

class EnvironmentAtlas {
public:
    // Of `cube` (sampled with `sampler`), which must outlive it; `kind` is not Cube.
    EnvironmentAtlas(const Context& context, EnvironmentMap kind, const GpuImage& cube, VkSampler sampler);

    EnvironmentMap kind() const { return kind_; }
    const GpuImage& image() const { return image_; }  // SHADER_READ_ONLY_OPTIMAL between updates
    // Sphere maps follow the main camera: remade every frame. Paraboloids
    // only when their cube changes.
    bool followsCamera() const { return kind_ == EnvironmentMap::Sphere; }

private:
    friend class ResamplePass;

    EnvironmentMap kind_;
    uint32_t cubeSize_;
    GpuImage image_;
    LevelTargets targets_;  // every level
};

class ResamplePass {
public:
    explicit ResamplePass(VkDevice device);

    // Every level of `atlas` from its cube, once the cube is ready for
    // compute shaders; then ready for fragment shaders. `frame`:
    // environmentFrame of the main camera.
    void record(VkCommandBuffer cmd, const EnvironmentAtlas& atlas, const glm::mat4& frame) const;

private:
    DescriptorSetLayout setLayout_;
    PipelineLayout layout_;
    Pipeline pipeline_;
};

}  // namespace engine
