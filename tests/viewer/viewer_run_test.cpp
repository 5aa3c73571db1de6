// The viewer as a person or CI runs it: in a window under Xvfb, on lavapipe,
// with validation (core and synchronisation) on wherever it is asked for.

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>

#include <gtest/gtest.h>

#include "gltf_files.h"
#include "image_compare.h"
#include "reflect/image/image_io.h"
#include "reflect/scene/probe_sites.h"
#include "run_viewer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

// The viewer's screenshot and render's image of the same scene, camera and
// time, for each way frames reach the window. Both come from the same
// renderer; the viewer's passes through the window's image (a blit between
// sRGB formats) and back.
TEST(ViewerRun, ScreenshotMatchesTheRenderTool) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_screenshot");
    const std::string common = " --width 320 --height 240 --time 0.75 --probe-size 64 --aa fxaa";
    const test::ToolResult rendered = test::runTool(REFLECT_RENDER_TOOL, "-o " + quoted(dir / "render.png") + common);
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    const engine::Pixels render = engine::readImage(dir / "render.png");
    for (const std::string path : {"swapchain", "x11-shm"}) {
        SCOPED_TRACE(path);
        const fs::path shot = dir / ("viewer-" + path + ".png");
        const test::ToolResult shown =
            test::runViewer("--present-via " + path + " --frames 3 --pause --no-overlay --validate --screenshot " +
                            quoted(shot) + common);
        ASSERT_EQ(shown.exitCode, 0) << shown.err;
        EXPECT_EQ(shown.err.find("validation"), std::string::npos) << shown.err;

        const engine::Pixels viewer = engine::readImage(shot);
        engine::Pixels diff;
        // Tolerance: every channel within 1 step on all but 0.1% of the
        // pixels. Blitting between sRGB formats decodes and re-encodes,
        // which a conformant device does exactly; the slack is for devices
        // that round.
        const test::ImageComparison c = test::compareImages(viewer, render, 1, &diff);
        if (c.sizeMatches) engine::writeImage(dir / ("diff-" + path + ".png"), diff);
        ASSERT_TRUE(c.sizeMatches) << viewer.width << "x" << viewer.height;
        EXPECT_LE(c.differingFraction, 0.001) << "see " << dir;
        EXPECT_LE(c.meanDifference, 0.05) << "see " << dir;
    }
}

// Xvfb has MIT-SHM but no DRI3, so lavapipe's own presentation would send
// each frame through the X socket: the viewer puts them through shared
// memory instead, and says so. Without MIT-SHM it falls back to a swapchain,
// and refuses x11-shm when asked for it by name.
TEST(ViewerRun, OnXvfbACpuDeviceShowsFramesThroughSharedMemory) {
    REQUIRE_XVFB();
    const std::string common = "--frames 3 --width 160 --height 120 --probe-size 16 --validate";
    const test::ToolResult result = test::runViewer(common);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    if (result.out.find("on llvmpipe") == std::string::npos)
        GTEST_SKIP() << "not on lavapipe (VK_DRIVER_FILES names another driver): " << result.out;
    EXPECT_NE(result.out.find("bits), x11-shm, median frame"), std::string::npos) << result.out;

    const test::ToolResult fallback = test::runViewerOnServer("-extension MIT-SHM", common);
    ASSERT_EQ(fallback.exitCode, 0) << fallback.err;
    EXPECT_NE(fallback.out.find("bits), fifo, median frame"), std::string::npos) << fallback.out;
    const test::ToolResult refused = test::runViewerOnServer("-extension MIT-SHM", "--present-via x11-shm " + common);
    EXPECT_EQ(refused.exitCode, 1) << refused.out;
    EXPECT_EQ(refused.err, "reflect-viewer: --present-via x11-shm: the X server offers no MIT-SHM\n");
}

// X turns FXAA on at run time (the frame targets are made anew): the last
// frame is what render writes with --aa fxaa, not what it writes without.
TEST(ViewerRun, XTurnsFxaaOnAtRunTime) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_fxaa_key");
    const std::string common = " --width 320 --height 240 --time 0.75 --probe-size 64";
    const test::ToolResult shown = test::runViewer("--aa none --frames 10 --pause --no-overlay --validate --script-key X "
                                                   "--screenshot " + quoted(dir / "viewer.png") + common);
    ASSERT_EQ(shown.exitCode, 0) << shown.err;
    EXPECT_EQ(shown.err.find("validation"), std::string::npos) << shown.err;
    for (const char* aa : {"fxaa", "none"}) {
        const fs::path out = dir / (std::string(aa) + ".png");
        const test::ToolResult rendered =
            test::runTool(REFLECT_RENDER_TOOL, "-o " + quoted(out) + common + " --aa " + aa);
        ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    }
    const engine::Pixels viewer = engine::readImage(dir / "viewer.png");
    const test::ImageComparison withFxaa = test::compareImages(viewer, engine::readImage(dir / "fxaa.png"), 1, nullptr);
    const test::ImageComparison without = test::compareImages(viewer, engine::readImage(dir / "none.png"), 1, nullptr);
    ASSERT_TRUE(withFxaa.sizeMatches && without.sizeMatches);
    EXPECT_LE(withFxaa.differingFraction, 0.001) << "see " << dir;
    EXPECT_GT(without.differingFraction, 0.01) << "see " << dir;
}

// The overlay is part of what is presented, and so of the screenshot; the
// picture around it is the same.
TEST(ViewerRun, OverlayIsDrawnOverThePicture) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_overlay");
    for (const std::string path : {"swapchain", "x11-shm"}) {
        SCOPED_TRACE(path);
        // Large enough that the panel leaves the bottom right corner free.
        const std::string common =
            " --present-via " + path + " --frames 2 --pause --width 640 --height 480 --probe-size 16";
        const fs::path plainShot = dir / ("plain-" + path + ".png"), overlayShot = dir / ("overlay-" + path + ".png");
        ASSERT_EQ(test::runViewer("--validate --no-overlay --screenshot " + quoted(plainShot) + common).exitCode, 0);
        const test::ToolResult shown = test::runViewer("--validate --screenshot " + quoted(overlayShot) + common);
        ASSERT_EQ(shown.exitCode, 0) << shown.err;
        const engine::Pixels plain = engine::readImage(plainShot);
        const engine::Pixels overlay = engine::readImage(overlayShot);
        ASSERT_EQ(plain.width, overlay.width);
        ASSERT_EQ(plain.height, overlay.height);
        auto differs = [&](uint32_t x, uint32_t y) { return std::memcmp(plain.at(x, y), overlay.at(x, y), 3) != 0; };
        size_t panel = 0, corner = 0;
        for (uint32_t y = 0; y < 40; ++y)
            for (uint32_t x = 0; x < 120; ++x) {
                panel += differs(20 + x, 20 + y);                              // the panel, top left
                corner += differs(plain.width - 1 - x, plain.height - 1 - y);  // far from it
            }
        EXPECT_GT(panel, 40u * 120u / 2);
        EXPECT_EQ(corner, 0u);
    }
}

// Sizes one after another, every 8 frames: smaller, a single pixel, a
// sliver, larger than at the start, and back.
TEST(ViewerRun, ScriptedResizesKeepValidationSilent) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_resize");
    for (const std::string path : {"swapchain", "x11-shm"}) {
        SCOPED_TRACE(path);
        const fs::path shot = dir / ("after-" + path + ".png");
        const test::ToolResult result =
            // An unreachable frame rate keeps the animated frames at reduced
            // resolution, upscaled, through every size.
            test::runViewer("--present-via " + path +
                            " --frames 64 --width 320 --height 240 --probe-size 16 --validate --target-fps 1000 "
                            "--script-resize 200x150,1x1,3x2,960x720,17x480,320x240 --screenshot " +
                            quoted(shot));
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_EQ(result.err.find("validation"), std::string::npos) << result.err;
        std::smatch made;
        ASSERT_TRUE(std::regex_search(result.out, made, std::regex(R"((\d+) window image set\(s\) made)")))
            << result.out;
        EXPECT_GE(std::stoi(made[1]), 7) << "one at the start and one per size: " << result.out;
        const engine::Pixels after = engine::readImage(shot);
        EXPECT_EQ(after.width, 320u);
        EXPECT_EQ(after.height, 240u);
    }
}

// Resident memory between a quarter of the way in (everything made, caches
// warm) and the end. The bound allows for the allocator's and lavapipe's
// fluctuation (up to 2.8 MiB seen with other tests running beside); a leak
// of 21 KiB a frame or more fails.
TEST(ViewerRun, MemoryDoesNotGrowOverHundredsOfFrames) {
    REQUIRE_XVFB();
    const test::ToolResult result = test::runViewer("--frames 400 --width 160 --height 120 --probe-size 16 --report-memory");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    std::smatch growth;
    ASSERT_TRUE(std::regex_search(result.out, growth, std::regex(R"(([-+][0-9.]+) MiB since frame (\d+))"))) << result.out;
    EXPECT_EQ(growth[2], "100");
    EXPECT_LT(std::stod(growth[1]), 6.0) << result.out;
}


// Files dropped on the window (scripted, through the same path as a real
// drop): what cannot be opened is one line on stderr and leaves the scene
// as it was; a good file replaces it, with frames in flight.
TEST(ViewerRun, DroppedFilesOpenOrLeaveTheSceneAsItWas) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_drop");
    std::ofstream(dir / "broken.gltf") << "{ this is not json";
    std::ofstream(dir / "notes.txt") << "not a scene";
    std::ofstream(dir / "triangle.gltf") << test::triangleGltf();
    const std::string common = " --frames 24 --pause --no-overlay --width 160 --height 120 --probe-size 16 --validate";

    const test::ToolResult plain = test::runViewer("--screenshot " + quoted(dir / "plain.png") + common);
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const test::ToolResult bad = test::runViewer("--screenshot " + quoted(dir / "kept.png") + " --script-drop " +
                                                 quoted(dir / "broken.gltf") + " --script-drop " +
                                                 quoted(dir / "notes.txt") + common);
    ASSERT_EQ(bad.exitCode, 0) << bad.err;
    EXPECT_EQ(lineCount(bad.err), 2u) << bad.err;
    EXPECT_NE(bad.err.find("broken.gltf"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("notes.txt: not a glTF file"), std::string::npos) << bad.err;
    EXPECT_TRUE(engine::readImage(dir / "kept.png").rgba == engine::readImage(dir / "plain.png").rgba)
        << "the scene shown changed after a failed drop";

    const test::ToolResult good = test::runViewer("--screenshot " + quoted(dir / "opened.png") + " --script-drop " +
                                                  quoted(dir / "triangle.gltf") + common);
    ASSERT_EQ(good.exitCode, 0) << good.err;
    EXPECT_TRUE(good.err.empty()) << good.err;
    EXPECT_FALSE(engine::readImage(dir / "opened.png").rgba == engine::readImage(dir / "plain.png").rgba);
}

// --probe and --no-probe name nodes of the scene on the command line: a scene
// dropped later, which lacks them, opens as it would without them.
TEST(ViewerRun, ProbeNodesOfTheFirstSceneDoNotStopADrop) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_drop_probes");
    std::ofstream(dir / "triangle.gltf") << test::triangleGltf();
    const std::string common = " --frames 16 --pause --no-overlay --width 160 --height 120 --probe-size 16 --validate"
                               " --script-drop " + quoted(dir / "triangle.gltf");

    const test::ToolResult plain = test::runViewer("--screenshot " + quoted(dir / "plain.png") + common);
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const test::ToolResult named = test::runViewer("--probe plastic_step --no-probe mirror_sphere --screenshot " +
                                                   quoted(dir / "named.png") + common);
    ASSERT_EQ(named.exitCode, 0) << named.err;
    EXPECT_TRUE(named.err.empty()) << named.err;
    EXPECT_TRUE(engine::readImage(dir / "named.png").rgba == engine::readImage(dir / "plain.png").rgba)
        << "the dropped scene was not opened, or not as without --probe/--no-probe; see " << dir;
}

// Opening a scene is the render tool's path, warnings included: the first
// scene and one dropped on the window both say which objects got no probe.
TEST(ViewerRun, ObjectsBeyondTheProbeLimitAreSaid) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_probe_limit");
    const fs::path scene = test::writeGltf(dir, "mirrors", test::mirrorTrianglesGltf(engine::kMaxProbes + 1));
    const test::ToolResult shown =
        test::runViewer(quoted(scene) + " --frames 10 --pause --no-overlay --width 64 --height 64 --probe-size 16"
                        " --screenshot " + quoted(dir / "shown.png") + " --script-drop " + quoted(scene));
    ASSERT_EQ(shown.exitCode, 0) << shown.err;
    const std::string warning = "warning: 1 more objects want a probe; the first 16 have one";
    const size_t first = shown.err.find(warning);
    ASSERT_NE(first, std::string::npos) << shown.err;
    EXPECT_NE(shown.err.find(warning, first + 1), std::string::npos) << "not said for the dropped scene: " << shown.err;
}

std::string contents(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Key screenshots (scripted F12 and P, through the same path as a person's
// key) take the first viewer-N.png not already there; one pressed for the
// run's last frame is written as well as --screenshot, from the same image.
TEST(ViewerRun, KeyScreenshotsKeepEarlierFilesAndShareTheLastFrame) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_key_screenshots");
    const std::string earlier = "an earlier session's screenshot";
    std::ofstream(dir / "viewer-1.png") << earlier;
    // Keys at frames 8 and 16, the last.
    const test::ToolResult result = test::runViewerIn(
        dir, "--frames 17 --pause --no-overlay --width 160 --height 120 --probe-size 16 --script-key P "
             "--script-key F12 --screenshot final.png");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;
    EXPECT_EQ(contents(dir / "viewer-1.png"), earlier);
    ASSERT_TRUE(fs::exists(dir / "viewer-2.png")) << result.out;
    ASSERT_TRUE(fs::exists(dir / "viewer-3.png")) << result.out;
    EXPECT_FALSE(fs::exists(dir / "viewer-4.png")) << result.out;
    const engine::Pixels last = engine::readImage(dir / "final.png");
    EXPECT_TRUE(engine::readImage(dir / "viewer-3.png").rgba == last.rgba);
    EXPECT_EQ(engine::readImage(dir / "viewer-2.png").width, last.width);
}

// A key screenshot that cannot be written is one line on stderr (and the
// panel's message), not the end of the session. /proc takes no new files,
// whoever runs the test, root included.
TEST(ViewerRun, AFailedKeyScreenshotIsAMessageAndTheSessionGoesOn) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_key_screenshot_fails");
    const test::ToolResult result = test::runViewerIn(
        "/proc", "--frames 17 --pause --width 160 --height 120 --probe-size 16 --script-key F12 --screenshot " +
                     quoted(dir / "final.png"));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_EQ(result.err.rfind("reflect-viewer: viewer-1.png: cannot write", 0), 0u) << result.err;
    EXPECT_NE(result.out.find("17 frames presented"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find(", first frame "), std::string::npos) << result.out;
    EXPECT_TRUE(fs::exists(dir / "final.png"));
}

// Before any window: a scene that cannot be read is one line and exit 1.
TEST(ViewerRun, UnreadableSceneIsAnErrorBeforeAnyWindow) {
    const fs::path dir = test::outputDir("viewer_bad_scene");
    for (const fs::path& scene : {dir / "missing.gltf", dir / "broken.gltf"}) {
        if (scene.filename() == "broken.gltf") std::ofstream(scene) << "{ this is not json";
        const test::ToolResult result = test::runViewerWithoutDisplay(quoted(scene) + " --frames 1");
        EXPECT_EQ(result.exitCode, 1) << result.err;
        EXPECT_EQ(lineCount(result.err), 1u) << result.err;
        EXPECT_EQ(result.err.rfind("reflect-viewer: ", 0), 0u) << result.err;
        EXPECT_NE(result.err.find(scene.filename().string()), std::string::npos) << result.err;
    }
}

// The walker walks in the viewer, validation silent; M steps from one
// animation to the next (circle alone, then all together), starting it from
// the rest pose: the last frame is what render shows with all of them. (A
// scripted key comes at the eighth frame.)
TEST(ViewerRun, TheWalkerWalksAndMSwitchesItsAnimation) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_walker");
    const fs::path walker = test::sourceDir() / "scenes" / "walker" / "walker.gltf";
    const std::string common = " --width 160 --height 120 --time 0.3 --probe-size 64 --aa none";
    const test::ToolResult walking = test::runViewer(quoted(walker) + " --frames 12 --no-overlay --validate" + common);
    ASSERT_EQ(walking.exitCode, 0) << walking.err;
    EXPECT_EQ(walking.err.find("validation"), std::string::npos) << walking.err;

    const test::ToolResult shown =
        test::runViewer(quoted(walker) + " --frames 12 --pause --no-overlay --validate --animation circle --script-key M "
                        "--screenshot " + quoted(dir / "viewer.png") + common);
    ASSERT_EQ(shown.exitCode, 0) << shown.err;
    for (const char* animation : {"all", "circle"}) {
        const test::ToolResult rendered =
            test::runTool(REFLECT_RENDER_TOOL, quoted(walker) + " -o " + quoted(dir / (std::string(animation) + ".png")) +
                                                   common + " --animation " + animation);
        ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    }
    const engine::Pixels viewer = engine::readImage(dir / "viewer.png");
    const test::ImageComparison all = test::compareImages(viewer, engine::readImage(dir / "all.png"), 1, nullptr);
    const test::ImageComparison circle = test::compareImages(viewer, engine::readImage(dir / "circle.png"), 1, nullptr);
    ASSERT_TRUE(all.sizeMatches && circle.sizeMatches);
    EXPECT_LE(all.differingFraction, 0.001) << "see " << dir;
    EXPECT_GT(circle.differingFraction, 0.001) << "see " << dir;
}

TEST(ViewerRun, WithoutADisplayTheErrorSaysWhatToDo) {
    const test::ToolResult result = test::runViewerWithoutDisplay("--frames 1");
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find("xvfb-run"), std::string::npos) << result.err;
}

TEST(ViewerRun, CommandLineMistakesExitTwoAndHelpExitsZero) {
    const test::ToolResult bad = test::runViewerWithoutDisplay("--frames nine");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(lineCount(bad.err), 1u) << bad.err;
    const test::ToolResult unwritable = test::runViewerWithoutDisplay("--screenshot /no/such/dir/out.png");
    EXPECT_EQ(unwritable.exitCode, 1);
    EXPECT_NE(unwritable.err.find("does not exist"), std::string::npos) << unwritable.err;
    const test::ToolResult help = test::runViewerWithoutDisplay("--help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_EQ(help.out.rfind("usage: reflect-viewer", 0), 0u);
    const test::ToolResult version = test::runViewerWithoutDisplay("--version");
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_NE(version.out.find("reflect-viewer "), std::string::npos);
}

}  // namespace
