#include "common/scene_opening.h"

#include <cstdio>

#include "common/data_files.h"
#include "common/tool_io.h"
#include "engine/context.h"
#include "engine/renderer.h"
#include "engine/scene_loader.h"

namespace cli {

std::filesystem::path scenePath(const SceneOptions& options) {
    return options.scene.empty() ? defaultScenePath() : std::filesystem::path(options.scene);
}

engine::Scene readScene(const std::filesystem::path& path) {
    engine::Scene scene = engine::loadScene(path);
    printSceneWarnings(scene);
    return scene;
}

std::unique_ptr<engine::GpuScene> uploadScene(const engine::Context& context, engine::Renderer& renderer,
                                              engine::Scene scene, float anisotropy,
                                              const engine::ProbeOptions& probes) {
    auto gpu = std::make_unique<engine::GpuScene>(context, std::move(scene), renderer.materialSetLayout(),
                                                  engine::GpuSceneOptions{anisotropy});
    if (const size_t left = renderer.setProbes(*gpu, probes))
        std::fprintf(stderr, "warning: %zu more objects want a probe; the first %zu have one (--no-probe chooses)\n",
                     left, engine::kMaxProbes);
    return gpu;
}

int validationExitStatus(const engine::Context& context, bool validate, const char* program) {
    if (!validate || context.validationMessageCount() == 0) return 0;
    std::fprintf(stderr, "%s: validation reported %u warning(s) or error(s)\n", program,
                 context.validationMessageCount());
    return 3;
}

}  // namespace cli
