// The render tool as a user meets it: exit codes, messages, files written.

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "gltf_files.h"
#include "reflect/image/image_io.h"
#include "reflect/scene/probe_sites.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

std::string renderTool() { return REFLECT_RENDER_TOOL; }

test::ToolResult render(const std::string& arguments) { return test::runTool(renderTool(), arguments); }

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }


TEST(RenderCli, HelpAndVersionExitZero) {
    auto help = render("--help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("usage: reflect-render"), std::string::npos);
    auto version = render("--version");
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_NE(version.out.find("reflect-render "), std::string::npos);
}

TEST(RenderCli, DefaultSceneRendersWithTimingLineAndSilentValidation) {
    fs::path dir = test::outputDir("cli_default");
    fs::path out = dir / "default.png";
    auto result = render("-o '" + out.string() + "' --width 320 --height 180 --validate");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;
    for (const char* phase : {"load", "device", "upload", "warm", "render", "encode", "total"})
        EXPECT_NE(result.out.find(phase), std::string::npos) << "timing line lacks " << phase << ": " << result.out;
    engine::Pixels pixels = engine::readImage(out);
    EXPECT_EQ(pixels.width, 320u);
    EXPECT_EQ(pixels.height, 180u);
    // No temporary file is left beside the output.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(RenderCli, AMissingDefaultSceneSaysWhereItWasLookedFor) {
    const fs::path dir = test::outputDir("cli_no_data");
    setenv("REFLECT_DATA_DIR", (dir / "elsewhere").c_str(), 1);
    auto result = render("-o '" + (dir / "out.png").string() + "'");
    unsetenv("REFLECT_DATA_DIR");
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find("the default scene is not at " + (dir / "elsewhere/scenes/default/default.gltf").string()),
              std::string::npos)
        << result.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(RenderCli, ObjectsBeyondTheProbeLimitAreSaidAndTheRestRender) {
    const fs::path dir = test::outputDir("cli_probe_limit");
    const fs::path scene = test::writeGltf(dir, "mirrors", test::mirrorTrianglesGltf(engine::kMaxProbes + 2));
    auto result = render("'" + scene.string() + "' -o '" + (dir / "out.png").string() +
                         "' --width 32 --height 32 --probe-size 16");
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.err.find("warning: 2 more objects want a probe; the first 16 have one"), std::string::npos)
        << result.err;
}

TEST(RenderCli, EveryDebugViewWritesItsOwnImage) {
    // The views a person reads when normal mapping or reflections look wrong: each renders,
    // and no two show the same thing.
    const fs::path dir = test::outputDir("cli_debug_views");
    std::vector<std::pair<std::string, engine::Pixels>> views;
    for (const char* view : {"basecolor", "normal", "geometric-normal", "tangent", "bitangent", "uv", "normal-texel",
                             "tangent-light", "diffuse", "metallic-roughness", "occlusion", "emissive", "reflection"}) {
        const fs::path out = dir / (std::string(view) + ".png");
        auto result = render("-o '" + out.string() + "' --width 160 --height 90 --debug " + view);
        ASSERT_EQ(result.exitCode, 0) << view << ": " << result.err;
        views.emplace_back(view, engine::readImage(out));
    }
    for (size_t i = 0; i < views.size(); ++i)
        for (size_t j = i + 1; j < views.size(); ++j)
            EXPECT_FALSE(views[i].second.rgba == views[j].second.rgba)
                << views[i].first << " and " << views[j].first << " look the same";
}

TEST(RenderCli, NoNormalMapsChangesTheImage) {
    const fs::path dir = test::outputDir("cli_no_normal_maps");
    ASSERT_EQ(render("-o '" + (dir / "mapped.png").string() + "' --width 160 --height 90").exitCode, 0);
    ASSERT_EQ(render("-o '" + (dir / "flat.png").string() + "' --width 160 --height 90 --no-normal-maps").exitCode, 0);
    EXPECT_FALSE(engine::readImage(dir / "mapped.png").rgba == engine::readImage(dir / "flat.png").rgba);
}

TEST(RenderCli, UsageErrorsExitTwoWithOneLine) {
    for (const char* args :
         {"--bogus", "--width", "--width abc", "--width 100000", "--height 0", "--samples 3", "--tonemap sepia",
          "--debug nonsense", "--exposure 1000", "--time -1", "--eye 0,0,1 --up 0,0,0", "''", "-o ''", "--eye 1,2",
          "--target 1,2,3", "--fov 200 --eye 0,0,1", "a.gltf b.gltf -o one.png"}) {
        auto result = render(args);
        EXPECT_EQ(result.exitCode, 2) << args;
        EXPECT_EQ(lineCount(result.err), 1u) << args << ": " << result.err;
        EXPECT_EQ(result.err.rfind("reflect-render: ", 0), 0u) << args << ": " << result.err;
    }
}

struct BadInput {
    const char* name;
    const char* fileName;
    std::string contents;
    const char* mentions;  // a word the message must contain
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

class RenderCliBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(RenderCliBadInput, ExitsOneWithOneLineAndWritesNothing) {
    const BadInput& input = GetParam();
    fs::path dir = test::outputDir(std::string("cli_bad_") + input.name);
    fs::path scene = dir / input.fileName;
    if (!input.contents.empty()) std::ofstream(scene, std::ios::binary) << input.contents;
    fs::path out = dir / "out.png";
    // An earlier result must survive a failed run untouched.
    std::ofstream(out) << "earlier";
    auto result = render("'" + scene.string() + "' -o '" + out.string() + "'");
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find(input.mentions), std::string::npos) << result.err;
    std::ifstream in(out);
    std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, "earlier");
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, RenderCliBadInput,
    testing::Values(BadInput{"missing", "nothing-here.gltf", "", "nothing-here.gltf"},
                    BadInput{"truncated", "truncated.gltf", test::triangleGltf().substr(0, 120), "truncated.gltf"},
                    BadInput{"not_gltf", "garbage.glb", "this is not a glb file at all", "garbage.glb"},
                    BadInput{"required_extension", "ext.gltf",
                             std::string(R"({"asset":{"version":"2.0"},"extensionsRequired":["KHR_texture_basisu"],)"
                                         R"("extensionsUsed":["KHR_texture_basisu"]})"),
                             "KHR_texture_basisu"},
                    // glTF 1.0 keeps its objects in dictionaries keyed by id.
                    BadInput{"gltf_1_0", "old.gltf",
                             R"({"asset":{"version":"1.0"},"scene":"s","scenes":{"s":{"nodes":["n"]}},)"
                             R"("nodes":{"n":{"meshes":["m"]}},"meshes":{"m":{"primitives":[]}}})",
                             "glTF 1.0, which is not supported: convert it to glTF 2.0"}),
    [](const testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(RenderCli, UnwritableOutputIsAnError) {
    fs::path dir = test::outputDir("cli_unwritable");
    fs::path scene = dir / "triangle.gltf";
    std::ofstream(scene) << test::triangleGltf();
    auto result = render("'" + scene.string() + "' -o /nonexistent-directory/out.png --width 16 --height 16");
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find("/nonexistent-directory/out.png"), std::string::npos) << result.err;

    auto unknown = render("'" + scene.string() + "' -o '" + (dir / "out.unknownformat").string() + "'");
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_NE(unknown.err.find("format"), std::string::npos) << unknown.err;
}

TEST(RenderCli, AFailedWriteLeavesNoFileBehind) {
    // The output name is taken by a directory: the image is rendered and
    // written to a temporary file, and the final rename fails.
    fs::path dir = test::outputDir("cli_failed_write");
    fs::create_directory(dir / "taken.png");
    auto result = render("-o '" + (dir / "taken.png").string() + "' --width 16 --height 16");
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find("taken.png"), std::string::npos) << result.err;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file was left";
}

TEST(RenderCli, LightsBeyondTheLimitAreNamedInAWarning) {
    fs::path dir = test::outputDir("cli_many_lights");
    gltf::GltfBuilder g = test::triangleDocument();
    std::string lights;
    for (int i = 0; i < 9; ++i) {
        lights += std::string(i ? "," : "") + R"({"type":"directional","intensity":0.1})";
        g.nodes.push_back(R"({"extensions":{"KHR_lights_punctual":{"light":)" + std::to_string(i) + "}}}");
    }
    g.scenes = {R"({"nodes":[0,1,2,3,4,5,6,7,8,9]})"};
    g.extraMembers += R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)" +
                      lights + "]}}";
    std::ofstream(dir / "lights.gltf") << g.json();
    auto result = render("'" + (dir / "lights.gltf").string() + "' -o '" + (dir / "out.png").string() +
                         "' --width 16 --height 16");
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.err.find("9 lights; the first 8 are used"), std::string::npos) << result.err;
}

TEST(RenderCli, PanoramaEnvironmentChangesTheImageAndABadOneIsAnError) {
    fs::path dir = test::outputDir("cli_environment");
    engine::Pixels panorama{8, 4, std::vector<uint8_t>(8 * 4 * 4, 255)};
    for (size_t i = 0; i < panorama.rgba.size(); i += 4) panorama.rgba[i + 1] = 40;  // magenta
    engine::writeImage(dir / "panorama.png", panorama);
    ASSERT_EQ(render("-o '" + (dir / "sky.png").string() + "' --width 64 --height 36").exitCode, 0);
    auto result = render("-o '" + (dir / "panorama_lit.png").string() + "' --width 64 --height 36 --env '" +
                         (dir / "panorama.png").string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_FALSE(engine::readImage(dir / "sky.png").rgba == engine::readImage(dir / "panorama_lit.png").rgba);

    auto missing = render("-o '" + (dir / "never.png").string() + "' --env '" + (dir / "nothing.jpg").string() + "'");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_EQ(lineCount(missing.err), 1u) << missing.err;
    EXPECT_NE(missing.err.find("nothing.jpg"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(dir / "never.png"));
}

TEST(RenderCli, TimeMovesTheDefaultScenesAnimation) {
    // The ember ring turns a quarter every second and loops after four; the
    // ball circles the mirror in eight. Their first keys are the rest pose.
    fs::path dir = test::outputDir("cli_time");
    auto at = [&](const std::string& name, const std::string& extra) {
        EXPECT_EQ(render("-o '" + (dir / name).string() + "' --width 96 --height 54 " + extra).exitCode, 0) << name;
        return engine::readImage(dir / name).rgba;
    };
    const auto rest = at("rest.png", ""), zero = at("zero.png", "--time 0"), one = at("one.png", "--time 1"),
               loop = at("loop.png", "--time 8");
    EXPECT_TRUE(rest == zero);
    EXPECT_FALSE(zero == one) << "the ring and the ball should have moved";
    EXPECT_TRUE(zero == loop) << "the animations should loop after eight seconds";
}

TEST(RenderCli, CameraIndexOutOfRangeIsAnError) {
    fs::path dir = test::outputDir("cli_camera");
    fs::path scene = dir / "triangle.gltf";
    std::ofstream(scene) << test::triangleGltf();
    auto result = render("'" + scene.string() + "' -o '" + (dir / "out.png").string() + "' --camera 3");
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_NE(result.err.find("camera"), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(RenderCli, DumpProbeWritesTheLiveCaptureAsACross) {
    // The default scene's mirror sphere has a probe: its cross is 4 x 3
    // faces. Without reflections the same option shows the environment.
    const fs::path dir = test::outputDir("cli_dump_probe");
    auto result = render("-o '" + (dir / "out.png").string() + "' --width 96 --height 54 --probe-size 32 --dump-probe '" +
                         (dir / "probe.png").string() + "' --dump-environment '" + (dir / "sky.png").string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("probe(s) of 32 x 32"), std::string::npos) << result.out;
    const engine::Pixels probe = engine::readImage(dir / "probe.png"), sky = engine::readImage(dir / "sky.png");
    EXPECT_EQ(probe.width, 4u * 32u);
    EXPECT_EQ(probe.height, 3u * 32u);
    EXPECT_EQ(sky.width, 4u * 64u) << "the sky gradient's cube is 64 a side";
    EXPECT_FALSE(probe.rgba == engine::readImage(dir / "out.png").rgba);
}

TEST(RenderCli, ReflectionOptionsChangeTheMirror) {
    const fs::path dir = test::outputDir("cli_reflections");
    auto at = [&](const std::string& name, const std::string& extra) {
        EXPECT_EQ(render("-o '" + (dir / name).string() + "' --width 96 --height 54 " + extra).exitCode, 0) << name;
        return engine::readImage(dir / name).rgba;
    };
    const auto live = at("live.png", ""), off = at("off.png", "--no-reflections"),
               removed = at("removed.png", "--no-probe mirror_sphere --no-probe gold_sphere_rough_0.05"),
               elsewhere = at("elsewhere.png", "--probe-at 0,3,3"),
               warped = at("warped.png", "--env-map paraboloid --paraboloid-capture warp");
    EXPECT_FALSE(live == off) << "the mirror should show the live room, not only the sky";
    EXPECT_TRUE(off == removed) << "removing every probe is the same as turning reflections off";
    EXPECT_FALSE(live == elsewhere) << "moving the probe should change what the mirror shows";
    EXPECT_FALSE(warped == off) << "a paraboloid drawn directly should show the room too";
}

TEST(RenderCli, BadProbeOptionsAreOneLineErrors) {
    const fs::path dir = test::outputDir("cli_bad_probe");
    const std::string out = " -o '" + (dir / "out.png").string() + "'";
    auto unknown = render("--probe teapot" + out);
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_EQ(lineCount(unknown.err), 1u) << unknown.err;
    EXPECT_NE(unknown.err.find("teapot"), std::string::npos) << unknown.err;
    auto size = render("--probe-size 8" + out);
    EXPECT_EQ(size.exitCode, 2);
    EXPECT_NE(size.err.find("--probe-size"), std::string::npos) << size.err;
    auto warp = render("--paraboloid-capture warp" + out);
    EXPECT_EQ(warp.exitCode, 2);
    EXPECT_NE(warp.err.find("needs --env-map paraboloid"), std::string::npos) << warp.err;
    auto dump = render("--env-map paraboloid --paraboloid-capture warp --dump-probe '" + (dir / "p.png").string() +
                       "'" + out);
    EXPECT_EQ(dump.exitCode, 2);
    EXPECT_EQ(lineCount(dump.err), 1u) << dump.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(RenderCli, FormatsWithoutABuiltInCodecGoThroughTheImageModule) {
    // The same render as PNG (libpng) and as TIFF (the OpenImageIO module).
    const fs::path dir = test::outputDir("cli_image_module");
    const std::string size = " --width 96 --height 54 --samples 1";
    ASSERT_EQ(render("-o '" + (dir / "out.png").string() + "'" + size).exitCode, 0);
    auto tiff = render("-o '" + (dir / "out.tif").string() + "'" + size);
    ASSERT_EQ(tiff.exitCode, 0) << tiff.err;
    const engine::Pixels png = engine::readImage(dir / "out.png");
    const engine::Pixels tif = engine::readImage(dir / "out.tif");
    ASSERT_EQ(tif.width, 96u);
    ASSERT_EQ(tif.height, 54u);
    EXPECT_EQ(tif.rgba, png.rgba);
}

TEST(RenderCli, AMissingImageModuleIsOneLineNamingIt) {
    // A copy of the program in a folder of its own finds no module beside it
    // (nor, on a machine without the project installed, in the install
    // folders): PNG still works, TIFF is one clear error before anything is
    // rendered.
    const fs::path dir = test::outputDir("cli_no_image_module");
    fs::create_directories(dir / "bin");
    const fs::path copy = dir / "bin" / "reflect-render";
    fs::copy_file(renderTool(), copy, fs::copy_options::overwrite_existing);
    setenv("REFLECT_DATA_DIR", test::sourceDir().c_str(), 1);
    auto png = test::runTool(copy.string(), "-o '" + (dir / "out.png").string() + "' --width 32 --height 18");
    auto tiff = test::runTool(copy.string(), "-o '" + (dir / "out.tif").string() + "' --width 32 --height 18");
    unsetenv("REFLECT_DATA_DIR");
    for (const char* installed : {REFLECT_MODULE_INSTALL_DIR, REFLECT_MODULE_PACKAGE_DIR})
        if (fs::exists(fs::path(installed) / "libreflect_oiio.so"))
            GTEST_SKIP() << "the image module is installed in " << installed;
    EXPECT_EQ(png.exitCode, 0) << png.err;
    EXPECT_NE(tiff.exitCode, 0);
    EXPECT_EQ(lineCount(tiff.err), 1u) << tiff.err;
    EXPECT_NE(tiff.err.find("libreflect_oiio.so"), std::string::npos) << tiff.err;
    EXPECT_FALSE(fs::exists(dir / "out.tif"));
}

TEST(RenderCli, HighDynamicRangePanoramasKeepTheirFullRange) {
    // A uniform panorama of radiance 4 (beyond any 8-bit file), seen at -3 EV
    // without tone mapping, is 0.5 in linear light; NaN and infinite texels
    // in the file must not spread.
    const fs::path dir = test::outputDir("cli_hdr_panorama");
    std::ofstream(dir / "triangle.gltf") << test::triangleGltf();
    for (const char* name : {"bright.exr", "bright.hdr"}) {
        const int width = 64, height = 32;
        std::vector<float> texels(size_t(width) * height * 3, 4.0f);
        texels[0] = std::numeric_limits<float>::quiet_NaN();
        texels[3] = std::numeric_limits<float>::infinity();
        auto output = OIIO::ImageOutput::create((dir / name).string());
        ASSERT_TRUE(output && output->open((dir / name).string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, texels.data()));
        output->close();
        const fs::path out = dir / (std::string(name) + ".png");
        // Looking away from the triangle: only the environment is in view.
        auto result = render("'" + (dir / "triangle.gltf").string() + "' -o '" + out.string() + "' --env '" +
                             (dir / name).string() +
                             "' --eye 0,0,-1 --target 0,0,-2 --width 32 --height 32 --tonemap none --exposure -3 --validate");
        ASSERT_EQ(result.exitCode, 0) << result.err;
        const engine::Pixels pixels = engine::readImage(out);
        for (uint32_t y = 0; y < 32; y += 5)
            for (uint32_t x = 0; x < 32; x += 5)
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(test::pixelLinear(pixels, x, y)[c], 0.5f, 0.02f)
                        << name << " pixel " << x << "," << y << " channel " << c;
    }
}

}  // namespace
