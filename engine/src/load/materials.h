#pragma once
// glTF materials (metallic-roughness, with KHR_texture_transform and
// KHR_materials_emissive_strength) -> Scene::materials.

#include <tiny_gltf.h>

#include "load/diagnostics.h"
#include "reflect/scene/scene.h"

namespace engine::gltf {

// Needs scene.textures filled, to check texture indices.
void buildMaterials(const tinygltf::Model& model, Diagnostics& diag, Scene& scene);

}  // namespace engine::gltf
