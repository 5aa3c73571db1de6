#include "common/tool_io.h"

#include <cstdio>
#include <string>

#include "reflect/base/error.h"
#include "reflect/image/image_io.h"
#include "reflect/scene/render_settings.h"

namespace cli {

void requireWritableImage(const std::filesystem::path& path) {
    if (const std::string problem = engine::imageTargetProblem(path); !problem.empty())
        throw engine::Error(path.string() + ": cannot write: " + problem);
}

void requireWritableFile(const std::filesystem::path& path) {
    if (const std::string problem = engine::fileTargetProblem(path); !problem.empty())
        throw engine::Error(path.string() + ": cannot write: " + problem);
}

void printSceneWarnings(const engine::Scene& scene) {
    for (const std::string& warning : scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    if (scene.lightInstances.size() > engine::kMaxLights)
        std::fprintf(stderr, "warning: the scene has %zu lights; the first %u are used\n", scene.lightInstances.size(),
                     engine::kMaxLights);
}

}  // namespace cli
