#pragma once
// The static environment: what every surface without a probe reflects, the
// background and the ambient light. A panorama's cube map, or the sky
// gradient's, remade only when its colours or its mip filter change. Each has a descriptor set
// of its own, so that no set a frame in flight reads is ever rewritten, and
// one that is replaced stays alive until every frame slot has been recorded
// again. (Making the new one waits for its own upload.)

#include <cstdint>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "passes/environment_atlas.h"
#include "passes/environment_binding.h"
#include "passes/frame_uniforms.h"
#include "reflect/environment/environment_map.h"
#include "reflect/scene/render_settings.h"
#include "reflect/upload/gpu_environment.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

class StaticEnvironment {
public:
    StaticEnvironment(const Context& context, uint32_t framesInFlight);

    void setPanorama(const RadianceImage& panorama, uint32_t cubeSize);
    // The sky gradient's cube map when there is no panorama, and the factor
    // on its radiance, for the frames recorded from now on.
    void prepare(const RenderSettings& settings);
    // When frame slot `slot` is recorded again (its last frame, and so every
    // earlier one, has completed): frees the environments no frame in flight
    // reads any more.
    void releaseUnused(uint32_t slot);
    bool ready() const { return current_.environment != nullptr; }
    // Counts the environments made: a new one, a new number.
    uint64_t generation() const { return generation_; }

    // With sphere maps every frame, with paraboloid maps once: the map
    // surfaces read, made from the cube (`frame`: environmentFrame of the
    // main camera).
    void recordResample(VkCommandBuffer cmd, const ResamplePass& resample, const glm::mat4& frame);

    const GpuEnvironment& environment() const { return *current_.environment; }
    VkDescriptorSet set() const { return current_.binding->set(); }
    EnvironmentLight light() const { return {&current_.environment->irradiance(), scale_}; }

private:
    struct Bound {
        std::unique_ptr<GpuEnvironment> environment;
        std::unique_ptr<EnvironmentAtlas> atlas;  // with sphere or paraboloid maps
        bool resampled = false;                   // whether the atlas was made from the cube yet
        std::unique_ptr<EnvironmentBinding> binding;
        uint32_t slotsToRecord = 0;  // once retired: a bit per frame slot to be recorded before it may go
    };
    void use(std::unique_ptr<GpuEnvironment> environment);

    const Context& context_;
    uint32_t framesInFlight_;
    DescriptorSetLayout layout_;
    Bound current_;
    std::vector<Bound> retired_;
    std::unique_ptr<CubeFaces> panorama_;  // level 0 of the panorama's cube, kept to filter again
    MipFilter filter_ = RenderSettings{}.environmentFilter;  // of current_
    EnvironmentMap map_ = RenderSettings{}.environmentMap;   // of current_
    SkyGradient sky_;     // what current_ was made from, when not a panorama
    float scale_ = 1.0f;  // on the environment's radiance
    uint64_t generation_ = 0;
};

}  // namespace engine
