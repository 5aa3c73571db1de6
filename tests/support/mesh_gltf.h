#pragma once
// Writes one-mesh glTF files for render tests that go through the loader.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/scene.h"

namespace test {

struct MeshGltf {
    std::vector<engine::Vertex> vertices;  // position, normal, uv0 (and tangent when `tangents`)
    std::vector<uint16_t> indices;
    bool tangents = false;
    std::string materialJson = "{}";           // the one material, as glTF JSON
    std::vector<std::string> imageUris;        // textures i -> images i, in order
};

std::filesystem::path writeMeshGltf(const std::filesystem::path& dir, const std::string& name, const MeshGltf& mesh);

}  // namespace test
