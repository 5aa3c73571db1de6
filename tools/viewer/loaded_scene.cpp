#include "loaded_scene.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "engine/error.h"
#include "engine/renderer.h"
#include "engine/scene_loader.h"

namespace viewer {

bool isGltfPath(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    return extension == ".gltf" || extension == ".glb";
}

engine::Scene readScene(const std::filesystem::path& path) {
    engine::Scene scene = engine::loadScene(path);
    for (const std::string& warning : scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    if (scene.lightInstances.size() > engine::Renderer::kMaxLights)
        std::fprintf(stderr, "warning: the scene has %zu lights; the first %u are used\n", scene.lightInstances.size(),
                     engine::Renderer::kMaxLights);
    return scene;
}

LoadedScene uploadScene(const engine::Context& context, engine::Renderer& renderer, engine::Scene scene,
                        const std::filesystem::path& path, const cli::SceneOptions& options) {
    LoadedScene loaded;
    loaded.path = path;
    for (const engine::MeshInstance& instance : scene.meshInstances)
        for (const engine::Primitive& primitive : scene.meshes[size_t(instance.mesh)].primitives)
            loaded.triangles += primitive.indexCount / 3;
    loaded.animated = !scene.animations.empty();
    loaded.gpu = std::make_unique<engine::GpuScene>(context, std::move(scene), renderer.materialSetLayout(),
                                                    engine::GpuSceneOptions{options.anisotropy});
    renderer.setProbes(*loaded.gpu, options.probes);
    renderer.warmUp(*loaded.gpu);
    return loaded;
}

}  // namespace viewer
