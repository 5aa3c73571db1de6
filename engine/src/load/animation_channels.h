#pragma once
// glTF animations (translation, rotation and scale channels) ->
// Scene::animations.

#include <tiny_gltf.h>

#include "reflect/scene/scene.h"
#include "load/diagnostics.h"

namespace engine::gltf {

// Needs scene.nodes filled, to check the target nodes.
void buildAnimations(const tinygltf::Model& model, Diagnostics& diag, Scene& scene);

}  // namespace engine::gltf
