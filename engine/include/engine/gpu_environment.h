#pragma once
// A static environment on the GPU: an RGBA16F cube map with its mip chain
// (the rougher a surface, the smaller the level it reflects), its sampler,
// and its diffuse irradiance.

#include <array>

#include <glm/glm.hpp>

#include "engine/environment_map.h"
#include "engine/resources.h"

namespace engine {

class Context;

class GpuEnvironment {
public:
    GpuEnvironment(const Context& context, const CubeFaces& cube);

    VkImageView view() const { return image_.view(); }
    VkSampler sampler() const { return sampler_.get(); }
    float maxLod() const { return float(image_.desc().mipLevels - 1); }
    const std::array<glm::vec3, 9>& irradiance() const { return irradiance_; }

private:
    GpuImage image_;
    GpuSampler sampler_;
    std::array<glm::vec3, 9> irradiance_;
};

}  // namespace engine
