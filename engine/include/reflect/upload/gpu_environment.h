#pragma once
// A static environment on the GPU: an RGBA16F cube map with its mip chain
// (the rougher a surface, the smaller the level it reflects), its sampler,
// and its diffuse irradiance.

#include <array>

#include <glm/glm.hpp>

#include "reflect/environment/cube_filter.h"
#include "reflect/environment/environment_map.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

// Trilinear and clamped, as every environment cube map is sampled.
GpuSampler createEnvironmentSampler(const Context& context);

class GpuEnvironment {
public:
    // Its mip levels filtered as `filter` says (cube_filter.h).
    GpuEnvironment(const Context& context, const CubeFaces& cube, MipFilter filter = MipFilter::Box);

    const GpuImage& image() const { return image_; }  // SHADER_READ_ONLY_OPTIMAL
    VkImageView view() const { return image_.view(); }
    VkSampler sampler() const { return sampler_.get(); }
    const std::array<glm::vec3, 9>& irradiance() const { return irradiance_; }

private:
    GpuImage image_;
    GpuSampler sampler_;
    std::array<glm::vec3, 9> irradiance_;
};

}  // namespace engine
