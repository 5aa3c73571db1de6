#pragma once
// Texture and environment lookups on the CPU, as the raster path's samplers
// make them at level 0: bilinear (or nearest, as the glTF sampler's
// magnification filter says) with the sampler's wrap modes, sRGB textures
// decoded before filtering; the static environment's cube bilinear within a
// face. Without screen-space derivatives there is no mip level to choose:
// a pixel's samples average the texture over its footprint instead.

#include <glm/glm.hpp>

#include "reflect/environment/environment_map.h"
#include "reflect/scene/scene.h"

namespace engine::trace {

// Linear RGBA of `texture` at `uv` (before any transform: the caller's).
glm::vec4 sampleTexture(const Scene& scene, const Texture& texture, glm::vec2 uv, bool srgb);

// Level 0 of the cube along `direction` (any length but zero).
glm::vec3 sampleCube(const CubeFaces& cube, const glm::vec3& direction);

}  // namespace engine::trace
