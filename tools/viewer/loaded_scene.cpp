#include "loaded_scene.h"

#include <algorithm>
#include <cctype>

#include "common/scene_opening.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/levels_of_detail.h"

namespace viewer {

bool isGltfPath(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    return extension == ".gltf" || extension == ".glb";
}

engine::ProbeOptions probesForDroppedScene(const engine::ProbeOptions& commandLine) {
    engine::ProbeOptions probes = commandLine;
    probes.add.clear();
    probes.remove.clear();
    return probes;
}

LoadedScene uploadScene(const engine::Context& context, engine::Renderer& renderer, engine::Scene scene,
                        const std::filesystem::path& path, const engine::GpuSceneOptions& upload,
                        const engine::ProbeOptions& probes, const engine::RenderSettings& settings, glm::uvec2 size,
                        bool upscale) {
    LoadedScene loaded;
    loaded.path = path;
    for (const engine::MeshInstance& instance : scene.meshInstances)
        for (const engine::Primitive& primitive : scene.meshes[size_t(instance.mesh)].primitives)
            loaded.triangles += primitive.indexCount / 3;
    loaded.animated = !scene.animations.empty();
    if (loaded.animated) loaded.restNodes = scene.nodes;
    // Drawn while the main pass draws at a reduced scale.
    if (upscale) engine::addLevelsOfDetail(scene);
    loaded.live = cli::uploadScene(context, std::move(scene), upload, probes);
    renderer.warmUp(*loaded.live, settings,
                    {engine::PostFilter::Fxaa, std::max(size.x, 1u), std::max(size.y, 1u), 1, upscale});
    return loaded;
}

}  // namespace viewer
