#pragma once
// glTF files the render, CLI and viewer tests write (with gltf_writer): one
// mesh of engine vertices, a triangle, a row of mirrors.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gltf_writer.h"
#include "reflect/scene/scene.h"

namespace test {

// Writes `json` as name.gltf in dir (with any extra files the caller wrote
// there) and returns its path.
std::filesystem::path writeGltf(const std::filesystem::path& dir, const std::string& name, const std::string& json);

struct MeshGltf {
    std::vector<engine::Vertex> vertices;  // position, normal, uv0 (and tangent when `tangents`)
    std::vector<uint16_t> indices;
    bool tangents = false;
    std::string materialJson = "{}";     // the one material, as glTF JSON
    std::vector<std::string> imageUris;  // textures i -> images i, in order
};

std::filesystem::path writeMeshGltf(const std::filesystem::path& dir, const std::string& name, const MeshGltf& mesh);

// A valid glTF of one triangle (no camera, no light), for tests that need
// any scene at all: as a document to add to, or as its JSON.
gltf::GltfBuilder triangleDocument();
std::string triangleGltf();
// That triangle as `count` mirrors side by side (metallic 1, roughness 0),
// each of which wants a live probe.
std::string mirrorTrianglesGltf(size_t count);

}  // namespace test
