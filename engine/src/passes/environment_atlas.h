#pragma once
// Sphere and dual-paraboloid maps (RenderSettings::environmentMap): a cube
// map resampled, level by level, into a 2D array of one layer (a sphere map,
// twice the cube's size, centred on the main camera's view axis) or two (a
// paraboloid per hemisphere, the cube's size), on the GPU
// (shaders/environment_resample.comp). The cube is still made and filtered
// as before; the main pass reads the map instead. Or a paraboloid map drawn
// directly (ParaboloidCapture::Warp), one pass per hemisphere, with its
// levels box-filtered from level 0.

#include <cstdint>
#include <vector>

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
    // A paraboloid map of side `size` to draw into.
    EnvironmentAtlas(const Context& context, uint32_t size);

    bool drawn() const { return !layerViews_.empty(); }
    // Drawn maps: level 0 of `layer`, to render into.
    VkImageView layerView(uint32_t layer) const { return layerViews_[layer].get(); }
    // Drawn maps: level 0 becomes a colour attachment after every earlier
    // read of the map.
    void beginDrawing(VkCommandBuffer cmd) const;
    // Drawn maps, after both layers' passes: each level is blitted from the
    // one above, then the map is ready for fragment shaders again.
    void finishDrawing(VkCommandBuffer cmd) const;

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
    LevelTargets targets_;  // resampled maps: every level
    std::vector<ImageView> layerViews_;  // drawn maps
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
