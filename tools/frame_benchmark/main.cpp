// reflect-frame-benchmark: the frame, measured in one process, each figure
// beside a minimal reference drawn in the same run (engine::ReferencePass),
// so that the ratios hold however fast the machine is today.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/data_files.h"
#include "common/scene_opening.h"
#include "generated_scenes.h"
#include "options.h"
#include "reflect/base/error.h"
#include "reflect/passes/render_target.h"
#include "reflect/vulkan/context.h"
#include "report.h"
#include "scene_benchmark.h"

namespace {

namespace fs = std::filesystem;

// The scene of that name, or why it cannot run here.
struct SceneChoice {
    std::optional<BenchmarkScene> scene;
    std::string skipped;
};

SceneChoice chooseScene(const std::string& name, const fs::path& assets) {
    if (name == "default") {
        const fs::path path = cli::defaultScenePath();
        return {BenchmarkScene{name, [path] { return cli::readScene(path); }, {}}, {}};
    }
    if (name == "helmet") {
        const fs::path model = assets / "models" / "DamagedHelmet" / "DamagedHelmet.gltf";
        const fs::path panorama = assets / "environments" / "footprint_court.jpg";
        for (const fs::path& needed : {model, panorama})
            if (!fs::exists(needed)) return {std::nullopt, "the shared asset " + needed.string() + " is absent"};
        return {BenchmarkScene{name, [model] { return cli::readScene(model); }, panorama}, {}};
    }
    if (name == "walker") {
        const fs::path path = cli::defaultScenePath().parent_path().parent_path() / "walker" / "walker.gltf";
        return {BenchmarkScene{name, [path] { return cli::readScene(path); }, {}, true}, {}};
    }
    if (name == "walker150k") return {BenchmarkScene{name, denseWalkerScene, {}, true}, {}};
    if (name == "mesh100k") return {BenchmarkScene{name, torusKnotScene, {}}, {}};
    return {BenchmarkScene{name, mirrorSpheresScene, {}}, {}};
}

int run(const BenchmarkOptions& options) {
    // Output problems are found before the work, not after it.
    if (!options.json.empty() && !options.json.parent_path().empty() && !fs::is_directory(options.json.parent_path()))
        throw engine::Error("cannot write " + options.json.string() + ": its folder does not exist");
    if (!options.images.empty() && !fs::is_directory(options.images))
        throw engine::Error("--images " + options.images.string() + " is not a folder");

    engine::ContextOptions contextOptions;
    contextOptions.validation = options.validate;
    const engine::Context context(contextOptions);
    const cli::AntiAliasingSetup antiAliasing = cli::setupOf(options.antiAliasing);
    RunInfo info{context.deviceName(), options.width, options.height, options.frames,
                 uint32_t(engine::supportedSampleCount(context, antiAliasing.samples)),
                 cli::nameOf(options.antiAliasing)};
    std::printf("reflect-frame-benchmark: %ux%u, %u frames per scene, --aa %s (%ux multisampling; the reference: 1x, "
                "no post pass), on %s\n",
                info.width, info.height, info.frames, info.antiAliasing.c_str(), info.samples, info.device.c_str());

    RunSettings settings{options.width,       options.height,       options.frames, antiAliasing,
                         options.deformation, options.detailPixels, options.images};
    std::vector<SceneFigures> measured;
    SkippedScenes skipped;
    for (const std::string& name : options.scenes) {
        const SceneChoice choice = chooseScene(name, options.assets);
        if (!choice.scene) {
            std::printf("\n%s: skipped, %s\n", name.c_str(), choice.skipped.c_str());
            skipped.push_back({name, choice.skipped});
            continue;
        }
        measured.push_back(benchmarkScene(context, *choice.scene, settings));
        printScene(stdout, measured.back());
        std::fflush(stdout);
    }
    printSummary(stdout, measured);
    if (!options.json.empty()) writeJson(options.json, info, measured, skipped);
    return cli::validationExitStatus(context, options.validate, "reflect-frame-benchmark");
}

}  // namespace

int main(int argc, char** argv) {
    BenchmarkOptions options;
    try {
        options = parseOptions(argc, argv);
    } catch (const cli::UsageError& e) {
        std::fprintf(stderr, "reflect-frame-benchmark: %s\n", e.what());
        return 2;
    }
    if (options.help) {
        std::fputs(usageText().c_str(), stdout);
        return 0;
    }
    try {
        return run(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "reflect-frame-benchmark: %s\n", e.what());
        return 1;
    }
}
