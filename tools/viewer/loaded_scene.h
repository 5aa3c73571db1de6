#pragma once
// Opening a scene for the viewer: load, upload, choose its probes, warm its
// materials. Either all of that succeeds or the error (engine::Error, one
// line) leaves the scene shown before untouched.

#include <cstddef>
#include <filesystem>
#include <memory>

#include "common/scene_options.h"
#include "engine/gpu_scene.h"
#include "engine/scene.h"

namespace engine {
class Context;
class Renderer;
}  // namespace engine

namespace viewer {

struct LoadedScene {
    std::filesystem::path path;
    std::unique_ptr<engine::GpuScene> gpu;
    size_t triangles = 0;  // drawn per frame, over all instances
    bool animated = false;
};

// Whether a dropped file looks like something to open (.gltf or .glb).
bool isGltfPath(const std::filesystem::path& path);

// The CPU half, which touches nothing on the GPU; warnings go to stderr.
engine::Scene readScene(const std::filesystem::path& path);
// The GPU half. The device must be idle: warming up uses the renderer's
// first frame slot. Should it fail, the renderer's probes may name the
// failed scene: setProbes() again for the scene kept.
LoadedScene uploadScene(const engine::Context& context, engine::Renderer& renderer, engine::Scene scene,
                        const std::filesystem::path& path, const cli::SceneOptions& options);

}  // namespace viewer
