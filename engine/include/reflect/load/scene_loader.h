#pragma once
// glTF 2.0 (.gltf with external files or data URIs, and .glb) -> Scene.
// Every malformed or hostile input ends in engine::Error with a one-line
// message naming the file and what is wrong; nothing is trusted.

#include <filesystem>
#include <optional>

#include "reflect/scene/scene.h"

namespace engine {

struct LoadOptions {
    int maxNodeDepth = 256;               // deeper hierarchies are rejected
    uint32_t maxImageDimension = 16384;   // per side, in pixels
    std::optional<int> scene;             // which of the file's scenes; none: its `scene`, else 0
    // External files only from the glTF file's folder and below, for files
    // from untrusted sources: glTF allows URIs like "../textures/a.png".
    bool confineFilesToFolder = false;
};

Scene loadScene(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace engine
