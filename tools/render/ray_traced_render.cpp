#include "ray_traced_render.h"

#include "reference_check.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common/scene_opening.h"
#include "common/scene_view.h"
#include "common/tool_io.h"
#include "reflect/environment/environment_map.h"
#include "reflect/image/image_io.h"
#include "reflect/raytrace/ray_tracer.h"
#include "reflect/scene/animate.h"
#include "shots.h"

int renderRayTraced(const RenderOptions& options) {
    namespace fs = std::filesystem;
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const fs::path scenePath = cli::scenePath(options.scene);
    const fs::path output = shotPath(outputPattern(options), scenePath, requestedCamera(options));
    cli::requireWritableImage(output);
    requireReadableReference(options, output);

    engine::Scene scene = cli::readScene(scenePath, options.scene.sceneIndex, options.scene.confineFiles);
    cli::applyVariant(scene, scenePath, options.scene.variant);
    const int animation = cli::chooseAnimation(scene, scenePath, options.scene.animation);
    if (options.scene.time) engine::animateScene(scene, *options.scene.time, animation);
    const engine::View view =
        cli::chooseView(options.scene, scene, float(options.scene.width) / float(options.scene.height));

    // The static environment exactly as the raster path builds it.
    const engine::RenderSettings& settings = options.scene.settings;
    engine::CubeFaces environment;
    if (!options.scene.environment.empty()) {
        environment = engine::cubeFromPanorama(engine::readRadianceImage(options.scene.environment), 256);
    } else {
        engine::SkyGradient colours = settings.sky;
        colours.intensity = 1.0f;
        environment = engine::cubeFromSky(colours, 64);
    }

    engine::RayTraceOptions trace;
    trace.width = options.scene.width;
    trace.height = options.scene.height;
    trace.samplesPerPixel = options.samplesPerPixel;
    trace.bounces = options.bounces;
    trace.seed = options.seed;
    // A bar on a terminal; nothing on a log that is not one.
    const bool terminal = isatty(fileno(stderr)) != 0;
    int shown = -1;
    trace.progress = [&](double done) {
        const int percent = int(done * 100.0);
        if (!terminal || percent == shown) return;
        shown = percent;
        const int filled = percent / 5;
        std::fprintf(stderr, "\rray tracing [%.*s%*s] %3d%%", filled, "####################", 20 - filled, "", percent);
        if (percent == 100) std::fputc('\n', stderr);
        std::fflush(stderr);
    };
    const auto traceStart = Clock::now();
    const engine::Pixels pixels = engine::rayTrace(scene, view, settings, environment, trace);
    const double traceMs = std::chrono::duration<double, std::milli>(Clock::now() - traceStart).count();
    engine::writeImage(output, pixels);
    std::printf("%s: %ux%u ray traced, %u sample(s) per pixel, %u bounce(s), seed %u | trace %.0f ms, total %.0f ms\n",
                output.string().c_str(), trace.width, trace.height, trace.samplesPerPixel, trace.bounces, trace.seed,
                traceMs, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    return checkAgainstReference(options, pixels, output);
}
