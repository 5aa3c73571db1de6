#pragma once
// glTF animations (translation, rotation and scale channels) ->
// Scene::animations.

#include <tiny_gltf.h>

#include "load/diagnostics.h"
#include "reflect/scene/scene.h"

namespace engine::gltf {

// Needs scene.nodes filled, to check the target nodes.
void buildAnimations(const tinygltf::Model& model, Diagnostics& diag, Scene& scene);

}  // namespace engine::gltf
