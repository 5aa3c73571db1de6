#pragma once

#include <filesystem>

namespace scenegen {

// What a freshly written file must contain when read back.
struct ExpectedContents {
    size_t nodes = 0;
    size_t meshes = 0;
    size_t materials = 0;
    size_t images = 0;
    size_t lights = 0;
    size_t cameras = 0;
};

// Loads the written glTF file with tinygltf, images included, and throws
// std::runtime_error on any error or warning, or when its contents differ
// from `expected`.
void verifyWrittenScene(const std::filesystem::path& gltfPath, const ExpectedContents& expected);

}  // namespace scenegen
