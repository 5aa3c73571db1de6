// reflect-render's batches: several scenes in one call, every camera of a
// scene (--camera all), and turntables (--turntable N). Each image of a batch
// must be the image the same scene and camera give alone.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gltf_files.h"
#include "reflect/image/image_difference.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

test::ToolResult render(const std::string& arguments) { return test::runTool(REFLECT_RENDER_TOOL, arguments); }

const std::string kSmall = " --width 96 --height 54 --aa none";

// The unit triangle seen by two cameras, from the front and from the left.
std::string twoCameraTriangle() {
    gltf::GltfBuilder g = test::triangleDocument();
    g.cameras = {R"({"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}})"};
    g.nodes.push_back(R"({"camera":0,"translation":[0.3,0.3,3]})");
    g.nodes.push_back(R"({"camera":0,"translation":[-3,0.3,0.3],"rotation":[0,-0.7071068,0,0.7071068]})");
    g.scenes = {R"({"nodes":[0,1,2]})"};
    return g.json();
}

}  // namespace

TEST(BatchCli, CameraAllRendersEveryCameraAsEachAlone) {
    const fs::path dir = test::outputDir("cli_camera_all");
    const fs::path scene = test::writeGltf(dir, "cameras", twoCameraTriangle());
    const test::ToolResult all =
        render(quoted(scene) + " --camera all -o " + quoted(dir / "{scene}_{camera}.png") + kSmall);
    ASSERT_EQ(all.exitCode, 0) << all.err;
    for (const char* camera : {"0", "1"}) {
        const fs::path alone = dir / (std::string("alone") + camera + ".png");
        ASSERT_EQ(render(quoted(scene) + " --camera " + camera + " -o " + quoted(alone) + kSmall).exitCode, 0);
        EXPECT_EQ(test::readFile(dir / (std::string("cameras_camera") + camera + ".png")), test::readFile(alone))
            << "camera " << camera;
    }
    EXPECT_NE(test::readFile(dir / "cameras_camera0.png"), test::readFile(dir / "cameras_camera1.png"));
    // Without {camera}, both would go to one file.
    const test::ToolResult oneFile = render(quoted(scene) + " --camera all -o " + quoted(dir / "one.png") + kSmall);
    EXPECT_EQ(oneFile.exitCode, 2);
    EXPECT_NE(oneFile.err.find("{camera}"), std::string::npos) << oneFile.err;
    // What does not depend on the cameras is checked for every scene first:
    // the second scene's missing folder ends the run before the first renders.
    fs::create_directories(dir / "cameras");
    const test::ToolResult missingFolder =
        render(quoted(scene) + " " + quoted(test::writeGltf(dir, "second", twoCameraTriangle())) +
               " --camera all -o " + quoted(dir / "{scene}" / "{camera}.png") + kSmall);
    EXPECT_EQ(missingFolder.exitCode, 1);
    EXPECT_NE(missingFolder.err.find("does not exist"), std::string::npos) << missingFolder.err;
    EXPECT_TRUE(fs::is_empty(dir / "cameras")) << "the first scene rendered before the second's folder was checked";
    EXPECT_EQ(render(quoted(scene) + " --camera all --camera 1 -o " + quoted(dir / "{camera}.png") + kSmall).exitCode,
              2);
    // A scene without cameras gives the tool's own framing, named default.
    const fs::path triangle = test::writeGltf(dir, "triangle", test::triangleGltf());
    ASSERT_EQ(render(quoted(triangle) + " --camera all -o " + quoted(dir / "{scene}_{camera}.png") + kSmall).exitCode,
              0);
    EXPECT_TRUE(fs::exists(dir / "triangle_default.png"));
}

TEST(BatchCli, SeveralScenesEachToTheirOwnFilesAsEachAlone) {
    const fs::path dir = test::outputDir("cli_several_scenes");
    const fs::path a = test::writeGltf(dir, "a", test::triangleGltf());
    const fs::path b = test::writeGltf(dir, "b", test::mirrorTrianglesGltf(3));
    const test::ToolResult both = render(quoted(a) + " " + quoted(b) + " -o " + quoted(dir / "{scene}.png") + kSmall);
    ASSERT_EQ(both.exitCode, 0) << both.err;
    for (const fs::path& scene : {a, b}) {
        const fs::path alone = dir / (scene.stem().string() + "_alone.png");
        ASSERT_EQ(render(quoted(scene) + " -o " + quoted(alone) + kSmall).exitCode, 0);
        EXPECT_EQ(test::readFile(dir / (scene.stem().string() + ".png")), test::readFile(alone)) << scene;
    }
    // Sequences of several scenes, each its own files.
    ASSERT_EQ(render(quoted(a) + " " + quoted(b) + " --frames 0-1 -o " + quoted(dir / "{scene}-{frame}.png") + kSmall)
                  .exitCode,
              0);
    for (const char* file : {"a-0.png", "a-1.png", "b-0.png", "b-1.png"}) EXPECT_TRUE(fs::exists(dir / file)) << file;

    // Refused before any work: a pattern without {scene}, two inputs of one name.
    fs::create_directories(dir / "other");
    const fs::path sameName = test::writeGltf(dir / "other", "a", test::triangleGltf());
    for (const std::string& bad : {quoted(a) + " " + quoted(b) + " -o " + quoted(dir / "one.png"),
                                   quoted(a) + " " + quoted(sameName) + " -o " + quoted(dir / "x_{scene}.png")}) {
        const test::ToolResult refused = render(bad + kSmall);
        EXPECT_EQ(refused.exitCode, 2) << bad << "\n" << refused.err;
        EXPECT_FALSE(fs::exists(dir / "one.png"));
        EXPECT_FALSE(fs::exists(dir / "x_a.png"));
    }
    // A missing second scene fails as a missing scene does, after the first is written.
    const test::ToolResult missing =
        render(quoted(a) + " " + quoted(dir / "missing.gltf") + " -o " + quoted(dir / "m_{scene}.png") + kSmall);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("missing.gltf"), std::string::npos) << missing.err;
}

// Frame n of a turntable of N frames is the camera turned 360 n / N degrees
// about the up axis: with --eye 0,1,4 and four frames, frame 1 is the still
// from (4, 1, 0), and frame 4 is frame 0 again.
TEST(BatchCli, TurntableFrameNIsTheEyeTurnedNTurnsOfN) {
    const fs::path dir = test::outputDir("cli_turntable");
    const std::string eye = " --eye 0,1,4 --target 0,0.3,0 --fps 1";
    const test::ToolResult turned =
        render("--turntable 4 --frames 0,1,4" + eye + " -o " + quoted(dir / "t{frame}.png") + kSmall);
    ASSERT_EQ(turned.exitCode, 0) << turned.err;
    // Frame 1 is at one second (--fps 1), as the still is.
    ASSERT_EQ(render("--eye 4,1,0 --target 0,0.3,0 --time 1 -o " + quoted(dir / "still.png") + kSmall).exitCode, 0);
    const engine::ImageDifference difference =
        engine::compareImages(engine::readImage(dir / "t1.png"), engine::readImage(dir / "still.png"), 8);
    EXPECT_LT(difference.rootMeanSquareError, 1.0) << "the turn's rounding may move an edge by a pixel, no more";
    EXPECT_NE(test::readFile(dir / "t0.png"), test::readFile(dir / "t1.png"));
    // A whole turn is the first view again, exactly (a still scene).
    const fs::path triangle = test::writeGltf(dir, "triangle", test::triangleGltf());
    ASSERT_EQ(
        render(quoted(triangle) + " --turntable 4 --frames 0,4" + eye + " -o " + quoted(dir / "w{frame}.png") + kSmall)
            .exitCode,
        0);
    EXPECT_EQ(test::readFile(dir / "w0.png"), test::readFile(dir / "w4.png"));

    // The framing camera's turntable (no --eye): every frame written, each
    // a different view.
    ASSERT_EQ(render("--turntable 3 -o " + quoted(dir / "f{frame}.png") + kSmall).exitCode, 0);
    EXPECT_NE(test::readFile(dir / "f0.png"), test::readFile(dir / "f1.png"));
    EXPECT_TRUE(fs::exists(dir / "f2.png"));
    EXPECT_FALSE(fs::exists(dir / "f3.png"));
    // A scene camera does not orbit.
    EXPECT_EQ(render("--turntable 3 --camera 0 -o " + quoted(dir / "c{frame}.png") + kSmall).exitCode, 2);
}
