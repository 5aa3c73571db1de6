#pragma once
// Reads a level of an RGBA16F cube map back to the host, for tests and for
// looking at what a probe saw (reflect-render --dump-probe).

#include "reflect/environment/environment_map.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

// `cube` must be idle on the device and in SHADER_READ_ONLY_OPTIMAL, where it
// is left; the result (`level`'s six faces) is in linear radiance.
CubeFaces readCubeFaces(const Context& context, const GpuImage& cube, uint32_t level = 0);

}  // namespace engine
