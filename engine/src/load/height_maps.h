#pragma once
// Materials authored with a height map (extras.heightTexture) get the
// normal map it implies, once the images are decoded.

#include "reflect/scene/scene.h"

namespace engine::gltf {

// For every material with a heightTexture: a normal-map image derived with
// heightToNormalMap (wrapping at the borders when the texture repeats), a
// texture for it with the height texture's sampler, and normalTexture
// pointing there. Materials sharing a height map and strength share the result.
void convertHeightMaps(Scene& scene);

}  // namespace engine::gltf
