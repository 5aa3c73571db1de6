#pragma once
// The split-sum approximation's second factor (Karis 2013): for a view at
// n.v and a GGX roughness, the scale A and bias B on f0 (with f90) that give
// the specular lobe's share of an environment of unit radiance, with the glTF
// BRDF's height-correlated Smith visibility. The shaders read it from the
// frame uniforms (gpu::FrameUniforms::splitSum), the ray tracer from here,
// both bilinear between texel centres as splitSumLookup reads it.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

// Texels along each axis: n.v across, roughness down.
inline constexpr uint32_t kSplitSumSize = 16;

// kSplitSumSize x kSplitSumSize (A, B), row by row; computed once.
const std::vector<glm::vec2>& splitSumTable();

glm::vec2 splitSumLookup(float nDotV, float roughness);

}  // namespace engine
