// The frame benchmark as a developer runs it: it finishes, writes every
// figure it prints, and says what it could not run. No timing is asserted:
// the machine's speed is no property of the program.

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

test::ToolResult frameBenchmark(const std::string& arguments) {
    return test::runTool(REFLECT_FRAME_BENCHMARK_TOOL, arguments);
}

using test::readFile;

// The text of the JSON object that follows "name": in `json`, braces
// included; empty when there is none.
std::string objectNamed(const std::string& json, const std::string& name) {
    const size_t key = json.find("\"" + name + "\": {");
    if (key == std::string::npos) return {};
    const size_t open = json.find('{', key);
    int depth = 0;
    for (size_t i = open; i < json.size(); ++i) {
        if (json[i] == '{') ++depth;
        if (json[i] == '}' && --depth == 0) return json.substr(open, i - open + 1);
    }
    return {};
}

// Whether `object` has `key` with a number (or, where allowed, null).
bool hasNumber(const std::string& object, const std::string& key, bool nullAllowed = false) {
    const std::regex number("\"" + key + "\": (-?[0-9]+(\\.[0-9]+)?" + (nullAllowed ? "|null" : "") + ")[,\n]");
    return std::regex_search(object, number);
}

TEST(FrameBenchmarkCli, TheWalkerWalksWithEitherDeformationAndValidationSilent) {
    for (const char* stage : {"compute", "vertex"}) {
        const auto result = frameBenchmark(std::string("--frames 3 --width 96 --height 64 --validate --scenes walker "
                                                       "--deformation ") + stage);
        EXPECT_EQ(result.exitCode, 0) << stage << ": " << result.err;
        EXPECT_TRUE(result.err.empty()) << stage << ": " << result.err;
        EXPECT_NE(result.out.find("\nwalker: 2910 triangles, 1 probe(s)"), std::string::npos) << result.out;
    }
}

TEST(FrameBenchmarkCli, EveryScenesFiguresReachTheJson) {
    const fs::path dir = test::outputDir("frame_benchmark");
    const fs::path json = dir / "figures.json";
    std::vector<std::string> scenes = {"default", "mesh100k", "probes16", "walker150k"};
    const fs::path assets = test::sharedAssetsDir();
    if (fs::exists(assets / "models" / "DamagedHelmet")) scenes.push_back("helmet");
    std::string list;
    for (const std::string& scene : scenes) list += (list.empty() ? "" : ",") + scene;

    const auto result = frameBenchmark("--frames 2 --width 96 --height 64 --validate --scenes " + list + " --assets '" +
                                       assets.string() + "' --json '" + json.string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;

    const std::string document = readFile(json);
    for (const char* key : {"width", "height", "frames", "samples"}) EXPECT_TRUE(hasNumber(document, key)) << key;
    const std::string measured = objectNamed(document, "scenes");
    for (const std::string& scene : scenes) {
        SCOPED_TRACE(scene);
        EXPECT_NE(result.out.find("\n" + scene + ": "), std::string::npos) << result.out;
        const std::string figures = objectNamed(measured, scene);
        ASSERT_FALSE(figures.empty()) << document;
        for (const char* key : {"triangles", "probes", "probe_size", "cpu_record_ms", "frame_ms", "gpu_frame_ms",
                                "gpu_deform_ms", "gpu_probes_ms", "gpu_main_ms", "gpu_post_ms", "gpu_other_ms",
                                "readback_ms", "gpu_readback_ms"})
            EXPECT_TRUE(hasNumber(figures, key)) << key << " in " << figures;
        const std::string firstFrame = objectNamed(figures, "first_frame");
        for (const char* key : {"total_ms", "load_ms", "renderer_ms", "upload_ms", "warm_ms", "render_ms"})
            EXPECT_TRUE(hasNumber(firstFrame, key)) << key << " in " << firstFrame;
        const std::string reference = objectNamed(figures, "reference");
        for (const char* key : {"constant_main_ms", "naive_main_ms", "naive_capture_ms", "naive_frame_ms",
                                "naive_frame_gpu_ms"})
            EXPECT_TRUE(hasNumber(reference, key)) << key << " in " << reference;
        // A scene without probes has no capture to compare; every other ratio is there.
        const std::string ratios = objectNamed(figures, "ratios");
        for (const char* key : {"main_to_naive_main", "main_to_constant_main", "frame_to_naive_frame",
                                "gpu_frame_to_naive_frame_gpu"})
            EXPECT_TRUE(hasNumber(ratios, key)) << key << " in " << ratios;
        const bool probes = scene == "default" || scene == "probes16";
        EXPECT_TRUE(hasNumber(ratios, "probes_to_naive_capture", !probes)) << ratios;
        const std::string memory = objectNamed(figures, "memory");
        for (const char* key : {"peak_resident_mb", "resident_growth_mb"})
            EXPECT_TRUE(hasNumber(memory, key)) << key << " in " << memory;
    }
    // The generated mirror scene has its sixteen probes, the knot none.
    EXPECT_TRUE(std::regex_search(objectNamed(measured, "probes16"), std::regex("\"probes\": 16,")));
    EXPECT_TRUE(std::regex_search(objectNamed(measured, "mesh100k"), std::regex("\"probes\": 0,")));
    EXPECT_TRUE(std::regex_search(objectNamed(measured, "mesh100k"), std::regex("\"triangles\": 100000,")));
}

TEST(FrameBenchmarkCli, AHelmetWithoutItsAssetsIsSkippedWithAReason) {
    const fs::path dir = test::outputDir("frame_benchmark_no_assets");
    const fs::path json = dir / "figures.json";
    const auto result = frameBenchmark("--frames 1 --width 32 --height 32 --scenes helmet --assets '" +
                                       (dir / "absent").string() + "' --json '" + json.string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("helmet: skipped, the shared asset " + (dir / "absent").string()), std::string::npos)
        << result.out;
    const std::string skipped = objectNamed(readFile(json), "skipped");
    EXPECT_NE(skipped.find("\"helmet\": \"the shared asset"), std::string::npos) << skipped;
}

TEST(FrameBenchmarkCli, AnUnknownSceneIsOneLineAndExitTwo) {
    const auto result = frameBenchmark("--scenes default,nothing");
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find("--scenes expects scenes among default, helmet, mesh100k, probes16, walker, "
                              "walker150k, not 'nothing'"),
              std::string::npos)
        << result.err;
}

}  // namespace
