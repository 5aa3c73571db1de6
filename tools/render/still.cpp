#include "still.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "lap_timer.h"
#include "reference_check.h"
#include "reflect/environment/cube_cross.h"
#include "reflect/image/image_io.h"
#include "reflect/output/headless.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/animate.h"
#include "reflect/vulkan/context.h"

namespace {

// --dump-probe and --dump-environment: what the probes and the static
// environment hold after the frame, as labelled crosses, at the frame's
// exposure. The static cube is stored at unit intensity (the shaders scale
// it), so its dump is scaled as the frame saw it; probes hold what they saw.
void writeCubeDumps(const RenderOptions& options, const engine::Renderer& renderer, const engine::LiveScene& scene) {
    const engine::RenderSettings& settings = options.scene.settings;
    const float exposure = std::exp2(settings.exposure);
    const float environmentExposure = exposure * (settings.environment ? settings.sky.intensity : 0.0f);
    if (!options.dumpProbe.empty()) {
        const bool liveProbe = scene.probeCount() > 0 && settings.reflections;
        engine::writeImage(options.dumpProbe, liveProbe
                                                  ? engine::cubeCross(scene.readProbe(0), exposure)
                                                  : engine::cubeCross(renderer.readEnvironment(), environmentExposure));
    }
    if (!options.dumpEnvironment.empty())
        engine::writeImage(options.dumpEnvironment, engine::cubeCross(renderer.readEnvironment(), environmentExposure));
}

// The GPU's side of the frame, as "NAME N ms" pairs.
void printGpuTimes(const engine::FrameTimings& gpu, const ShotDevice& device, const engine::LiveScene& scene) {
    // A single frame captures every face of every probe.
    const uint32_t probes = gpu.probeFaces / 6;
    // A paraboloid drawn directly is two images (hemispheres), a cube six.
    const bool warped = scene.probeEnvironmentMap() == engine::EnvironmentMap::Paraboloid &&
                        scene.probeParaboloidCapture() == engine::ParaboloidCapture::Warp;
    if (probes > 0)
        std::printf("  GPU: %u probe(s) of %u x %u x %u (%.1f MiB) in %.1f ms (%.1f ms each), ", probes,
                    scene.probeSize(), scene.probeSize(), warped ? 2u : 6u,
                    double(scene.probeMemoryBytes()) / (1024.0 * 1024.0), gpu.probeMs, gpu.probeMs / probes);
    else
        std::printf("  GPU: no probes, ");
    if (gpu.posedPrimitives > 0)
        std::printf("deformation %.1f ms (%u primitive(s)), ", gpu.deformMs, gpu.posedPrimitives);
    std::printf("main pass %.1f ms (%ux%u, %u sample(s)), ", gpu.mainMs, device.target.sceneWidth(),
                device.target.sceneHeight(), unsigned(device.target.samples()));
    const engine::PostFilter post = device.target.postFilter();
    if (post == engine::PostFilter::None)
        std::printf("no post pass\n");
    else
        std::printf("post pass: %s %.1f ms\n", post == engine::PostFilter::Fxaa ? "fxaa" : "downsample", gpu.postMs);
}

}  // namespace

int renderStill(const RenderOptions& options, const Shot& shot, const ShotDevice& device, engine::LiveScene& scene,
                const SetUpTimes& setUp) {
    const auto start = Clock::now();
    auto t = start;
    // Posed after the upload, as each frame of a sequence is: the scene is
    // uploaded at rest either way, so that a frame alone and the same frame
    // in any sequence are the same.
    if (options.scene.time) engine::animateScene(scene.scene(), *options.scene.time, shot.animation);
    const engine::View view = shotView(options, shot.camera, scene.scene(), shot.restBounds, 0);
    engine::Pixels pixels =
        engine::renderToPixels(device.context, device.renderer, scene, device.target, view, options.scene.settings);
    const double renderMs = millisecondsSince(t);
    const std::filesystem::path output = shotPath(outputPattern(options), shot.scenePath, shot.camera);
    engine::writeImage(output, pixels);
    writeCubeDumps(options, device.renderer, scene);
    const double encodeMs = millisecondsSince(t);

    const double setUpMs = setUp.loadMs + setUp.waitMs + setUp.uploadMs + setUp.warmMs;
    std::printf(
        "%s: %ux%u on %s | load %.0f ms, device %.0f ms (alongside load, then waited %.0f ms), upload %.0f ms, "
        "warm %.0f ms, render %.0f ms, encode %.0f ms, total %.0f ms\n",
        output.string().c_str(), options.scene.width, options.scene.height, device.context.deviceName().c_str(),
        setUp.loadMs, setUp.deviceMs, setUp.waitMs, setUp.uploadMs, setUp.warmMs, renderMs, encodeMs,
        setUpMs + renderMs + encodeMs);
    if (const std::optional<engine::FrameTimings> gpu = device.renderer.timings(0)) printGpuTimes(*gpu, device, scene);
    return checkAgainstReference(options, pixels, output);
}
