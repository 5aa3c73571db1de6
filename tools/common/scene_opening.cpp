#include "common/scene_opening.h"

#include <algorithm>
#include <cstdio>

#include "common/data_files.h"
#include "common/tool_io.h"
#include "reflect/base/error.h"
#include "reflect/load/scene_loader.h"
#include "reflect/scene/animate.h"
#include "reflect/scene/variants.h"
#include "reflect/vulkan/context.h"

namespace cli {

std::filesystem::path scenePath(const SceneOptions& options) {
    return options.scene.empty() ? defaultScenePath() : std::filesystem::path(options.scene);
}

engine::Scene readScene(const std::filesystem::path& path, std::optional<int> sceneIndex, bool confineFiles) {
    engine::LoadOptions options;
    options.scene = sceneIndex;
    options.confineFilesToFolder = confineFiles;
    engine::Scene scene = engine::loadScene(path, options);
    printSceneWarnings(scene);
    return scene;
}

std::string quotedName(const std::string& name) {
    std::string out = "'";
    for (char c : name.substr(0, 80)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    return out + (name.size() > 80 ? "...'" : "'");
}

namespace {

// "0 'a', 1 'b', ...": the first twenty of a file's names, for a message.
std::string listOfNames(const std::vector<std::string>& names) {
    std::string list;
    for (size_t i = 0; i < names.size() && i < 20; ++i)
        list += (i ? ", " : "") + std::to_string(i) + (names[i].empty() ? "" : " " + quotedName(names[i]));
    return names.size() > 20 ? list + ", ..." : list;
}

}  // namespace

void applyVariant(engine::Scene& scene, const std::filesystem::path& path, const std::string& name) {
    if (name.empty()) return;
    const std::optional<int> variant = engine::findVariant(scene, name);
    if (!variant) {
        throw engine::Error(path.string() + ": has no material variant " + quotedName(name) +
                            (scene.variants.empty() ? " (it has none)" : " (it has " + listOfNames(scene.variants) + ")"));
    }
    engine::selectVariant(scene, variant);
}

int chooseAnimation(const engine::Scene& scene, const std::filesystem::path& path, const std::string& which) {
    if (which == "all") return engine::kAllAnimations;
    // A name first, then an index, as for variants.
    const std::vector<engine::Animation>& animations = scene.animations;
    for (size_t i = 0; i < animations.size(); ++i)
        if (animations[i].name == which) return int(i);
    if (!which.empty() && std::all_of(which.begin(), which.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        which.size() < 9 && size_t(std::stoi(which)) < animations.size())
        return std::stoi(which);
    std::vector<std::string> names;
    for (const engine::Animation& a : animations) names.push_back(a.name);
    throw engine::Error(path.string() + ": has no animation " + quotedName(which) +
                        (animations.empty() ? " (it has none)" : " (it has " + listOfNames(names) + ")"));
}

std::unique_ptr<engine::LiveScene> uploadScene(const engine::Context& context, engine::Scene scene,
                                               const engine::GpuSceneOptions& upload,
                                               const engine::ProbeOptions& probes) {
    auto live =
        std::make_unique<engine::LiveScene>(context, engine::GpuScene(context, std::move(scene), upload), probes);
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
