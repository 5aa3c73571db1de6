#include "common/scene_opening.h"

#include <cstdio>

#include "common/data_files.h"
#include "common/tool_io.h"
#include "reflect/load/scene_loader.h"
#include "reflect/vulkan/context.h"

namespace cli {

std::filesystem::path scenePath(const SceneOptions& options) {
    return options.scene.empty() ? defaultScenePath() : std::filesystem::path(options.scene);
}

engine::Scene readScene(const std::filesystem::path& path) {
    engine::Scene scene = engine::loadScene(path);
    printSceneWarnings(scene);
    return scene;
}

std::unique_ptr<engine::LiveScene> uploadScene(const engine::Context& context, engine::Scene scene, float anisotropy,
                                               const engine::ProbeOptions& probes) {
    auto live = std::make_unique<engine::LiveScene>(
        context, engine::GpuScene(context, std::move(scene), engine::GpuSceneOptions{anisotropy}), probes);
    if (const size_t left = live->probesLeftOut())
        std::fprintf(stderr, "warning: %zu more objects want a probe; the first %zu have one (--no-probe chooses)\n",
                     left, engine::kMaxProbes);
    return live;
}

int validationExitStatus(const engine::Context& context, bool validate, const char* program) {
    if (!validate || context.validationMessageCount() == 0) return 0;
    std::fprintf(stderr, "%s: validation reported %u warning(s) or error(s)\n", program,
                 context.validationMessageCount());
    return 3;
}

}  // namespace cli
