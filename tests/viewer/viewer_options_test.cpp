// The viewer's command line: its own options, and the options it shares with
// render meaning what they mean there.

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "viewer_options.h"

namespace {

viewer::ViewerOptions parse(std::vector<const char*> args) {
    args.insert(args.begin(), "viewer");
    return viewer::parseViewerOptions(int(args.size()), args.data());
}

TEST(ViewerOptions, DefaultsAreAWindowOfTheDefaultSceneInFifo) {
    const viewer::ViewerOptions o = parse({});
    EXPECT_TRUE(o.scene.scene.empty());
    EXPECT_EQ(o.scene.width, 1280u);
    EXPECT_EQ(o.scene.height, 720u);
    EXPECT_EQ(o.presentMode, viewer::PresentMode::Fifo);
    EXPECT_EQ(o.presentPath, viewer::PresentPath::Auto);
    EXPECT_FALSE(o.frames);
    EXPECT_TRUE(o.overlay);
    EXPECT_FALSE(o.pause);
    EXPECT_TRUE(o.scene.settings.normalMaps);
    EXPECT_TRUE(o.scene.settings.reflections);
    EXPECT_TRUE(o.scene.settings.environment);
    EXPECT_EQ(o.scene.antiAliasing, cli::AntiAliasing::Fxaa);
    EXPECT_EQ(o.probeUpdate, engine::ProbeUpdate::OnChange);
    EXPECT_EQ(o.probeFacesPerFrame, viewer::kDefaultProbeFacesPerFrame);
    EXPECT_EQ(o.targetFps, 30.0);
}

TEST(ViewerOptions, ProbeUpdatesAndTheFrameRateTarget) {
    const viewer::ViewerOptions o =
        parse({"--probe-update", "always", "--probe-faces-per-frame", "0", "--target-fps", "0"});
    EXPECT_EQ(o.probeUpdate, engine::ProbeUpdate::Always);
    EXPECT_EQ(o.probeFacesPerFrame, 0u);
    EXPECT_EQ(o.targetFps, 0.0);
    EXPECT_EQ(parse({"--probe-update", "once", "--target-fps", "60"}).probeUpdate, engine::ProbeUpdate::Once);
}

TEST(ViewerOptions, AntiAliasingTakesTheWindowsModesAndSamplesAsTheirSynonym) {
    EXPECT_EQ(parse({"--aa", "none"}).scene.antiAliasing, cli::AntiAliasing::None);
    EXPECT_EQ(parse({"--aa", "msaa8"}).scene.antiAliasing, cli::AntiAliasing::Msaa8);
    EXPECT_EQ(parse({"--samples", "1"}).scene.antiAliasing, cli::AntiAliasing::None);
    EXPECT_EQ(parse({"--samples", "4"}).scene.antiAliasing, cli::AntiAliasing::Msaa4);
    for (const char* stills : {"ssaa2", "ssaa4"}) {
        try {
            parse({"--aa", stills});
            ADD_FAILURE() << stills << " accepted";
        } catch (const cli::UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("is for stills (reflect-render)"), std::string::npos) << e.what();
        }
    }
}

TEST(ViewerOptions, TestingOptions) {
    const viewer::ViewerOptions o = parse({"scene.glb", "--frames", "12", "--screenshot", "out.png", "--width", "320",
                                           "--height", "240", "--no-overlay", "--pause", "--report-memory",
                                           "--present-mode", "immediate", "--script-resize", "200x100,1x1,640x480",
                                           "--script-drop", "a.gltf", "--script-drop", "b,c.glb", "--script-key",
                                           "F12", "--script-key", "Shift+G"});
    EXPECT_EQ(o.scene.scene, "scene.glb");
    EXPECT_EQ(o.frames, 12u);
    EXPECT_EQ(o.screenshot, "out.png");
    EXPECT_EQ(o.scene.width, 320u);
    EXPECT_EQ(o.scene.height, 240u);
    EXPECT_FALSE(o.overlay);
    EXPECT_TRUE(o.pause);
    EXPECT_TRUE(o.reportMemory);
    EXPECT_EQ(o.presentMode, viewer::PresentMode::Immediate);
    EXPECT_EQ(parse({"--present-via", "x11-shm"}).presentPath, viewer::PresentPath::X11Shm);
    EXPECT_EQ(parse({"--present-via", "swapchain"}).presentPath, viewer::PresentPath::Swapchain);
    ASSERT_EQ(o.scriptResize.size(), 3u);
    EXPECT_EQ(o.scriptResize[0], glm::uvec2(200, 100));
    EXPECT_EQ(o.scriptResize[1], glm::uvec2(1, 1));
    EXPECT_EQ(o.scriptResize[2], glm::uvec2(640, 480));
    EXPECT_EQ(o.scriptDrop, (std::vector<std::string>{"a.gltf", "b,c.glb"}));
    ASSERT_EQ(o.scriptKeys.size(), 2u);
    EXPECT_EQ(o.scriptKeys[0].key, GLFW_KEY_F12);
    EXPECT_EQ(o.scriptKeys[0].mods, 0);
    EXPECT_EQ(o.scriptKeys[1].key, GLFW_KEY_G);
    EXPECT_EQ(o.scriptKeys[1].mods, GLFW_MOD_SHIFT);
}

TEST(ViewerOptions, SharedOptionsMeanWhatTheyMeanForRender) {
    const viewer::ViewerOptions o =
        parse({"--eye", "1,2,3", "--target", "0,1,0", "--fov", "30", "--time", "1.5", "--samples", "2", "--debug",
               "normal", "--tonemap", "aces", "--exposure", "-1", "--no-normal-maps", "--no-reflections",
               "--no-environment", "--probe-size", "64", "--probe", "a", "--no-probe", "b", "--probe-at", "0,1,0",
               "--validate", "--device", "0", "--anisotropy", "8", "--deformation", "vertex",
               "--confine-files", "--probe-box", "none"});
    ASSERT_TRUE(o.scene.explicitCamera);
    EXPECT_EQ(o.scene.explicitCamera->eye, glm::vec3(1, 2, 3));
    EXPECT_EQ(o.scene.explicitCamera->target, glm::vec3(0, 1, 0));
    EXPECT_EQ(o.scene.explicitCamera->fovDegrees, 30.0f);
    EXPECT_EQ(o.scene.time, 1.5f);
    EXPECT_EQ(o.scene.antiAliasing, cli::AntiAliasing::Msaa2);
    EXPECT_EQ(o.scene.settings.debugView, engine::DebugView::Normal);
    EXPECT_EQ(o.scene.settings.tonemap, engine::Tonemap::Aces);
    EXPECT_EQ(o.scene.settings.exposure, -1.0f);
    EXPECT_FALSE(o.scene.settings.normalMaps);
    EXPECT_FALSE(o.scene.settings.reflections);
    EXPECT_FALSE(o.scene.settings.environment);
    EXPECT_EQ(o.scene.probes.size, 64u);
    EXPECT_EQ(o.scene.probes.add, std::vector<std::string>{"a"});
    EXPECT_EQ(o.scene.probes.remove, std::vector<std::string>{"b"});
    EXPECT_EQ(o.scene.probes.position, glm::vec3(0, 1, 0));
    EXPECT_EQ(o.scene.probes.parallax, engine::ProbeParallax::None);
    EXPECT_EQ(parse({}).scene.probes.parallax, engine::ProbeParallax::Box);
    EXPECT_TRUE(o.scene.validate);
    EXPECT_EQ(o.scene.device, 0);
    EXPECT_EQ(o.scene.upload.maxAnisotropy, 8.0f);
    EXPECT_EQ(o.scene.upload.deformation, engine::DeformationStage::VertexShader);
    EXPECT_TRUE(o.scene.confineFiles);
}

TEST(ViewerOptions, MistakesAreUsageErrorsThatSayWhatIsWrong) {
    auto message = [](std::vector<const char*> args) -> std::string {
        try {
            parse(std::move(args));
        } catch (const cli::UsageError& e) {
            return e.what();
        }
        return "(accepted)";
    };
    EXPECT_NE(message({"--frames", "0"}).find("--frames"), std::string::npos);
    EXPECT_NE(message({"--frames"}).find("needs a value"), std::string::npos);
    EXPECT_NE(message({"--present-mode", "vsync"}).find("fifo"), std::string::npos);
    EXPECT_NE(message({"--present-via", "wayland"}).find("x11-shm"), std::string::npos);
    EXPECT_NE(message({"--script-resize", "100"}).find("WxH"), std::string::npos);
    EXPECT_NE(message({"--script-resize", "0x10"}).find("between"), std::string::npos);
    EXPECT_NE(message({"--bogus"}).find("unknown option --bogus"), std::string::npos);
    EXPECT_NE(message({"a.gltf", "b.gltf"}).find("more than one scene"), std::string::npos);
    EXPECT_NE(message({"--target", "0,0,0"}).find("need --eye"), std::string::npos);
    EXPECT_NE(message({"--eye", "1,1,1", "--camera", "0"}).find("exclude"), std::string::npos);
    EXPECT_NE(message({"--probe-size", "8"}).find("--probe-size"), std::string::npos);
    EXPECT_NE(message({"--debug", "none"}).find("--debug expects"), std::string::npos);
    EXPECT_NE(message({"--script-key", "PrintScreen"}).find("--script-key expects a key"), std::string::npos);
    EXPECT_NE(message({"--probe-update", "never"}).find("on-change"), std::string::npos);
    EXPECT_NE(message({"--probe-faces-per-frame", "7"}).find("--probe-faces-per-frame"), std::string::npos);
    EXPECT_NE(message({"--probe-box", "fit"}).find("--probe-box"), std::string::npos);
    EXPECT_NE(message({"--target-fps", "-1"}).find("--target-fps"), std::string::npos);
}

TEST(ViewerOptions, HelpListsTheViewersOwnAndTheSharedOptions) {
    const std::string& text = viewer::viewerUsageText();
    for (const char* option :
         {"--frames", "--screenshot", "--present-mode", "--present-via", "--no-overlay", "--pause", "--script-resize",
          "--report-memory", "--script-drop", "--script-key", "--probe-update", "--probe-faces-per-frame",
          "--target-fps", "--eye", "--camera", "--time", "--debug", "--probe-size", "--validate"})
        EXPECT_NE(text.find(option), std::string::npos) << option;
    EXPECT_NE(text.find("fxaa (default"), std::string::npos);
}

}  // namespace
