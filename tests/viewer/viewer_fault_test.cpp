// The viewer when the machine misbehaves (faults injected through
// REFLECT_INJECT_FAULT, reflect/base/fault_injection.h, and an X server
// killed under it): one line, a non-zero exit, no screenshot half-written or
// left from a broken run; a failed reload keeps the scene that was shown.

#include <algorithm>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "reflect/image/image_io.h"
#include "run_viewer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

const std::string kOld = "an earlier screenshot";

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

size_t filesIn(const fs::path& dir) {
    size_t count = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++count;
    return count;
}

void expectOneLineFailure(const test::ToolResult& result, const std::string& what) {
    EXPECT_EQ(result.exitCode, 1) << what << ": " << result.err;
    EXPECT_EQ(result.err.rfind("reflect-viewer: ", 0), 0u) << what << ": " << result.err;
    EXPECT_EQ(lineCount(result.err), 1u) << what << ": " << result.err;
}

}  // namespace

TEST(ViewerFaults, ALostSurfaceEndsWithOneLineAndKeepsTheOldScreenshot) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_fault_surface");
    std::ofstream(dir / "shot.png") << kOld;
    const test::ToolResult result = test::runViewerWithEnvironment(
        "REFLECT_INJECT_FAULT=surface-lost:12",
        "--present-via swapchain --frames 40 --width 160 --height 120 --probe-size 16 --validate --screenshot " +
            quoted(dir / "shot.png"));
    expectOneLineFailure(result, "a lost surface");
    EXPECT_NE(result.err.find("the window was lost (vkAcquireNextImageKHR gave VK_ERROR_SURFACE_LOST_KHR)"),
              std::string::npos)
        << result.err;
    EXPECT_EQ(test::readFile(dir / "shot.png"), kOld);
    EXPECT_EQ(filesIn(dir), 1u) << "a temporary file was left in " << dir;
}

// The X server killed while the viewer draws: the viewer ends within
// seconds (`timeout` would exit 124), with its own line; which one depends
// on who notices first, Xlib (the connection) or the driver (the surface).
TEST(ViewerFaults, AKilledXServerEndsTheViewerWithOneLine) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_fault_x_server");
    std::ofstream(dir / "shot.png") << kOld;
    const std::string script = "Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>" + quoted(dir / "display") +
                               " 2>/dev/null & x=$!\n" + "for i in $(seq 100); do [ -s " + quoted(dir / "display") +
                               " ] && break; sleep 0.1; done\n" + "DISPLAY=:$(cat " + quoted(dir / "display") +
                               ") timeout 60 '" + test::viewerTool() +
                               "' --frames 1000000 --width 160 --height 120 --probe-size 16 --screenshot " +
                               quoted(dir / "shot.png") + " & v=$!\nsleep 5; kill $x; wait $v\n";
    std::ofstream(dir / "kill_x.sh") << script;
    const test::ToolResult result = test::runTool("sh", quoted(dir / "kill_x.sh"));
    expectOneLineFailure(result, "a killed X server");
    EXPECT_NE(result.err.find("reflect-viewer: the window was lost"), std::string::npos) << result.err;
    EXPECT_EQ(test::readFile(dir / "shot.png"), kOld);
    EXPECT_EQ(filesIn(dir), 3u) << "a temporary file was left in " << dir;  // shot.png, display, kill_x.sh
}

// The N-th device-memory allocation fails, for N = 1, 2, ... until the run
// makes fewer: while the first scene loads, the viewer cannot start (one
// line, exit 1); while the dropped walker uploads, the drop fails with one
// line and the first scene is drawn on as if nothing had been dropped.
TEST(ViewerFaults, EachFailedAllocationEitherStopsTheStartOrLeavesTheSceneShown) {
    REQUIRE_XVFB();
    const fs::path dir = test::outputDir("viewer_fault_memory");
    const std::string common = " --frames 24 --pause --no-overlay --width 160 --height 120 --probe-size 16 --validate";
    const std::string drop = " --script-drop " + quoted(test::sourceDir() / "scenes/walker/walker.gltf");
    const test::ToolResult plain = test::runViewer("--screenshot " + quoted(dir / "plain.png") + common);
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const engine::Pixels shown = engine::readImage(dir / "plain.png");

    int startFailures = 0, dropFailures = 0;
    bool ranThrough = false;
    for (int n = 1; n <= 200 && !ranThrough; ++n) {
        const std::string what = "allocation " + std::to_string(n);
        const fs::path shot = dir / ("shot-" + std::to_string(n) + ".png");
        const test::ToolResult result = test::runViewerWithEnvironment(
            "REFLECT_INJECT_FAULT=device-memory:" + std::to_string(n), "--screenshot " + quoted(shot) + common + drop);
        if (result.exitCode != 0) {
            expectOneLineFailure(result, what);
            EXPECT_NE(result.err.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << what << ": " << result.err;
            EXPECT_FALSE(fs::exists(shot)) << what;
            ++startFailures;
        } else if (!result.err.empty()) {
            EXPECT_EQ(lineCount(result.err), 1u) << what << ": " << result.err;
            EXPECT_NE(result.err.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << what << ": " << result.err;
            EXPECT_TRUE(engine::readImage(shot).rgba == shown.rgba) << what << ": the failed drop changed the picture";
            ++dropFailures;
        } else {
            EXPECT_FALSE(engine::readImage(shot).rgba == shown.rgba) << what << ": the walker was not opened";
            ranThrough = true;
        }
    }
    EXPECT_TRUE(ranThrough) << "more than 200 allocations";
    EXPECT_GE(startFailures, 3);
    EXPECT_GE(dropFailures, 1);
}
