#pragma once
// glTF meshes -> Scene::meshes, appending every primitive's vertices to
// Scene::vertices and its triangle list (absolute indices) to Scene::indices.

#include <tiny_gltf.h>

#include "load/diagnostics.h"
#include "reflect/scene/scene.h"

namespace engine::gltf {

// Needs scene.materials filled, to check material indices.
void buildMeshes(const tinygltf::Model& model, Diagnostics& diag, Scene& scene);

}  // namespace engine::gltf
