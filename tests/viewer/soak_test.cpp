// The viewer run long under Xvfb, with validation on: frames with live
// probes and animation, scripted resizes, and files dropped one after
// another, alternating good and broken. Each holds its resident memory: at
// most 2 MiB more at the end than a quarter of the way in (--report-memory),
// when everything is made and warm.
//
// CI runs the short form. The long form (10,000 frames, 500 resizes, 101
// drops; about twelve minutes) runs by hand:
//   REFLECT_SOAK=long build/tests/viewer_tests --gtest_filter='ViewerSoak.*'
// Each test prints its figures.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gltf_files.h"
#include "run_viewer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

constexpr double kGrowthBoundMiB = 2.0;
constexpr uint32_t kScriptInterval = 8;  // frames between the viewer's --script-* steps
// At full resolution throughout (--target-fps 0): with dynamic resolution,
// the scale and the probe faces of each frame follow the machine's load,
// and on a loaded machine the validation layer's own memory grows with
// them (from frame 600 to 2400: +5.2 MiB with validation, +0.14 without).
// ViewerRun.MemoryDoesNotGrowOverHundredsOfFrames holds the viewer's own
// memory with dynamic resolution on.
const std::string kCommon = " --width 160 --height 120 --probe-size 16 --target-fps 0 --validate --report-memory";

bool longForm() { return test::envOr("REFLECT_SOAK", "") == "long"; }

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

// Resident memory growth since a quarter of the way in, as the viewer's
// exit lines give it; checks the run was clean.
double checkedGrowthMiB(const test::ToolResult& result, const std::string& what) {
    EXPECT_EQ(result.exitCode, 0) << what << ": " << result.err;
    EXPECT_EQ(result.err.find("validation"), std::string::npos) << what << ": " << result.err;
    std::smatch growth;
    if (!std::regex_search(result.out, growth, std::regex(R"(([-+][0-9.]+) MiB since frame (\d+))"))) {
        ADD_FAILURE() << what << ": no memory line in: " << result.out;
        return 0.0;
    }
    std::smatch summary;
    std::regex_search(result.out, summary, std::regex(R"(reflect-viewer: .*)"));
    std::cout << "[soak] " << what << ": " << growth[0] << "; " << summary[0] << std::endl;
    const double mib = std::stod(growth[1]);
    EXPECT_LE(mib, kGrowthBoundMiB) << what << ": " << result.out;
    return mib;
}

}  // namespace

TEST(ViewerSoak, FramesWithLiveProbesAndAnimation) {
    REQUIRE_XVFB();
    const uint32_t frames = longForm() ? 10000 : 1200;
    const test::ToolResult result = test::runViewer("--frames " + std::to_string(frames) + kCommon);
    checkedGrowthMiB(result, std::to_string(frames) + " frames");
    EXPECT_TRUE(result.err.empty()) << result.err;
}

// Sizes from a fixed pseudo-random sequence, from a single pixel to twice
// the start in each direction. The steps around the quarter and the last
// are the starting size, so that both measurements see the same targets.
TEST(ViewerSoak, ScriptedResizes) {
    REQUIRE_XVFB();
    const uint32_t resizes = longForm() ? 500 : 60;
    std::vector<std::string> sizes;
    uint32_t state = 12345;
    const auto next = [&](uint32_t below) {
        state = state * 1664525u + 1013904223u;
        return 1 + (state >> 8) % below;
    };
    for (uint32_t i = 0; i < resizes; ++i) {
        const bool start = i + 1 == resizes || (i + 3 >= resizes / 4 && i <= resizes / 4 + 2);
        sizes.push_back(start ? "160x120" : std::to_string(next(320)) + "x" + std::to_string(next(240)));
    }
    std::string list;
    for (const std::string& size : sizes) list += (list.empty() ? "" : ",") + size;
    const uint32_t frames = kScriptInterval * (resizes + 1);
    const test::ToolResult result =
        test::runViewer("--frames " + std::to_string(frames) + " --script-resize " + list + kCommon);
    checkedGrowthMiB(result, std::to_string(resizes) + " resizes");
    std::smatch made;
    ASSERT_TRUE(std::regex_search(result.out, made, std::regex(R"((\d+) window image set\(s\) made)"))) << result.out;
    EXPECT_GE(std::stoul(made[1]), resizes / 2) << result.out;
}

// Good files (the default scene and the walker, in turn) and broken ones
// (four kinds, in turn); the last drop is the default scene again, which the
// viewer also opened at the quarter, so both measurements hold the same scene.
TEST(ViewerSoak, DropsAlternatingGoodAndBrokenFiles) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_soak_drops");
    std::ofstream(dir / "not-json.gltf") << "{ this is not json";
    std::ofstream(dir / "missing-texture.gltf")
        << R"({"asset":{"version":"2.0"},"images":[{"uri":"nowhere.png"}],"textures":[{"source":0}]})";
    std::ofstream(dir / "truncated.glb").write("glTF\x02\0\0\0", 8);
    std::ofstream(dir / "notes.txt") << "not a scene";
    const std::vector<fs::path> good = {test::sourceDir() / "scenes/default/default.gltf",
                                        test::sourceDir() / "scenes/walker/walker.gltf"};
    const std::vector<fs::path> broken = {dir / "not-json.gltf", dir / "missing-texture.gltf", dir / "truncated.glb",
                                          dir / "notes.txt"};
    const uint32_t drops = longForm() ? 100 : 20;
    std::string arguments;
    for (uint32_t i = 0; i < drops; ++i) {
        const fs::path& file = i % 2 == 0 ? good[(i / 2) % good.size()] : broken[(i / 2) % broken.size()];
        arguments += " --script-drop " + quoted(file);
    }
    arguments += " --script-drop " + quoted(good[0]);
    const uint32_t frames = kScriptInterval * (drops + 2);
    const test::ToolResult result = test::runViewer("--frames " + std::to_string(frames) + arguments + kCommon);
    checkedGrowthMiB(result, std::to_string(drops + 1) + " drops");
    EXPECT_EQ(lineCount(result.err), drops / 2) << "one line for each broken file: " << result.err;
}
