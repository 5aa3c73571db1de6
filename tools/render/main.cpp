// render: a glTF scene in, an image out, no window.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <new>
#include <optional>
#include <string>

#include <malloc.h>

#include <cstdlib>
#include <vector>

#include "common/interrupts.h"
#include "common/scene_opening.h"
#include "common/scene_view.h"
#include "common/tool_io.h"
#include "options.h"
#include "ray_traced_render.h"
#include "reference_check.h"
#include "reflect/base/error.h"
#include "reflect/base/huge_pages.h"
#include "reflect/environment/cube_cross.h"
#include "reflect/image/image_io.h"
#include "reflect/output/headless.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/animate.h"
#include "reflect/scene/camera.h"
#include "reflect/upload/gpu_scene.h"
#include "reflect/vulkan/context.h"
#include "sequence.h"

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point& start) {
    auto now = Clock::now();
    double ms = std::chrono::duration<double, std::milli>(now - start).count();
    start = now;
    return ms;
}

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
        engine::writeImage(options.dumpProbe, liveProbe ? engine::cubeCross(scene.readProbe(0), exposure)
                                                        : engine::cubeCross(renderer.readEnvironment(), environmentExposure));
    }
    if (!options.dumpEnvironment.empty())
        engine::writeImage(options.dumpEnvironment, engine::cubeCross(renderer.readEnvironment(), environmentExposure));
}

int run(const RenderOptions& options) {
    namespace fs = std::filesystem;
    const fs::path scenePath = cli::scenePath(options.scene);
    const fs::path output = outputPath(options, scenePath);
    // Output problems are found before the work, not after it: each frame's.
    for (const fs::path& path : {output, fs::path(options.dumpProbe), fs::path(options.dumpEnvironment)})
        if (!path.empty() && options.frames.empty()) cli::requireWritableImage(path);
    for (const uint32_t frame : options.frames) cli::requireWritableImage(outputPath(options, scenePath, frame));
    requireReadableReference(options, output);
    const std::vector<uint32_t> frames = framesToRender(options, scenePath);
    if (!options.frames.empty() && frames.empty()) {
        std::printf("0 frame(s) rendered, %zu skipped\n", options.frames.size());
        return 0;
    }

    const auto start = Clock::now();

    // The device and its pipelines need nothing from the scene: they are made
    // on a second thread while this one loads and decodes.
    struct Device {
        std::unique_ptr<engine::Context> context;
        VkSampleCountFlagBits samples;
        engine::PostFilter post;
        std::unique_ptr<engine::Renderer> renderer;
        std::unique_ptr<engine::RenderTarget> target;
        double ms;
    };
    std::future<Device> deviceReady = std::async(std::launch::async, [&] {
        // The panorama is read and turned into a cube map here too: it needs
        // nothing from the scene either.
        auto t = Clock::now();
        engine::ContextOptions contextOptions;
        contextOptions.validation = options.scene.validate;
        contextOptions.deviceIndex = options.scene.device;
        Device d;
        d.context = std::make_unique<engine::Context>(contextOptions);
        const cli::AntiAliasingSetup aa = cli::setupOf(options.scene.antiAliasing);
        d.samples = engine::supportedSampleCount(*d.context, aa.samples);
        d.post = aa.fxaa ? engine::PostFilter::Fxaa
               : aa.supersampling > 1 ? engine::PostFilter::Supersample
                                      : engine::PostFilter::None;
        d.target = std::make_unique<engine::RenderTarget>(*d.context, options.scene.width, options.scene.height,
                                                          d.samples, d.post, aa.supersampling);
        d.renderer = std::make_unique<engine::Renderer>(*d.context, d.samples);
        if (!options.scene.environment.empty()) {
            d.renderer->setPanorama(engine::readRadianceImage(options.scene.environment));
        }
        d.ms = millisecondsSince(t);
        return d;
    });

    auto t = start;
    engine::Scene scene = cli::readScene(scenePath, options.scene.sceneIndex, options.scene.confineFiles);
    const double loadMs = millisecondsSince(t);
    if (options.listVariants) {
        // Names as the file has them, but each on one line.
        for (size_t i = 0; i < scene.variants.size(); ++i) {
            std::string name = scene.variants[i];
            for (char& c : name)
                if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
            std::printf("%zu: %s\n", i, name.c_str());
        }
        return 0;
    }
    cli::applyVariant(scene, scenePath, options.scene.variant);
    const int animation = cli::chooseAnimation(scene, scenePath, options.scene.animation);

    Device device = deviceReady.get();
    const engine::Context& context = *device.context;
    const double waitMs = millisecondsSince(t);
    const std::unique_ptr<engine::LiveScene> liveScene =
        cli::uploadScene(context, std::move(scene), options.scene.upload, options.scene.probes);
    const double uploadMs = millisecondsSince(t);
    device.renderer->warmUp(*liveScene, options.scene.settings, {device.post, options.scene.width, options.scene.height,
                                         device.target->supersampling()});
    const double warmMs = millisecondsSince(t);

    if (!options.frames.empty()) {
        renderSequence(options, scenePath, frames, animation, {context, *device.renderer, *device.target}, *liveScene);
        const double totalMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::printf("%zu frame(s) rendered, %zu skipped, %ux%u on %s | set-up %.0f ms, total %.0f ms\n", frames.size(),
                    options.frames.size() - frames.size(), options.scene.width, options.scene.height,
                    context.deviceName().c_str(), loadMs + waitMs + uploadMs + warmMs, totalMs);
        return cli::validationExitStatus(context, options.scene.validate, "reflect-render");
    }

    // Posed after the upload, as each frame of a sequence is: the scene is
    // uploaded at rest either way, so that a frame alone and the same frame
    // in any sequence are the same.
    if (options.scene.time) engine::animateScene(liveScene->scene(), *options.scene.time, animation);
    const engine::View view =
        cli::chooseView(options.scene, liveScene->scene(), float(options.scene.width) / float(options.scene.height));
    engine::Pixels pixels =
        engine::renderToPixels(context, *device.renderer, *liveScene, *device.target, view, options.scene.settings);
    const double renderMs = millisecondsSince(t);
    engine::writeImage(output, pixels);
    writeCubeDumps(options, *device.renderer, *liveScene);
    const double encodeMs = millisecondsSince(t);

    std::printf("%s: %ux%u on %s | load %.0f ms, device %.0f ms (alongside load, then waited %.0f ms), upload %.0f ms, "
                "warm %.0f ms, render %.0f ms, encode %.0f ms, total %.0f ms\n",
                output.string().c_str(), options.scene.width, options.scene.height, context.deviceName().c_str(), loadMs, device.ms,
                waitMs, uploadMs, warmMs, renderMs, encodeMs,
                std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    if (const std::optional<engine::FrameTimings> gpu = device.renderer->timings(0)) {
        // A single frame captures every face of every probe.
        const uint32_t probes = gpu->probeFaces / 6;
        // A paraboloid drawn directly is two images (hemispheres), a cube six.
        const bool warped = liveScene->probeEnvironmentMap() == engine::EnvironmentMap::Paraboloid &&
                            liveScene->probeParaboloidCapture() == engine::ParaboloidCapture::Warp;
        if (probes > 0)
            std::printf("  GPU: %u probe(s) of %u x %u x %u (%.1f MiB) in %.1f ms (%.1f ms each), ", probes,
                        liveScene->probeSize(), liveScene->probeSize(), warped ? 2u : 6u,
                        double(liveScene->probeMemoryBytes()) / (1024.0 * 1024.0), gpu->probeMs, gpu->probeMs / probes);
        else
            std::printf("  GPU: no probes, ");
        // "NAME N ms" pairs, as reflect-benchmark reads them.
        if (gpu->posedPrimitives > 0)
            std::printf("deformation %.1f ms (%u primitive(s)), ", gpu->deformMs, gpu->posedPrimitives);
        std::printf("main pass %.1f ms (%ux%u, %u sample(s)), ", gpu->mainMs, device.target->sceneWidth(),
                    device.target->sceneHeight(), unsigned(device.samples));
        if (device.post == engine::PostFilter::None) std::printf("no post pass\n");
        else
            std::printf("post pass: %s %.1f ms\n", device.post == engine::PostFilter::Fxaa ? "fxaa" : "downsample",
                        gpu->postMs);
    }
    const int reference = checkAgainstReference(options, pixels, output);
    const int validation = cli::validationExitStatus(context, options.scene.validate, "reflect-render");
    return validation != 0 ? validation : reference;
}

}  // namespace

// Touching fresh memory costs a page fault per 4 KiB, which on virtual
// machines is expensive, and a render of a textured model touches hundreds
// of megabytes (decoded images, their decoders' buffers, device memory, which
// lavapipe takes from malloc). So: blocks up to 32 MiB come from the heap and
// stay there once freed, for reuse by all threads; and the heap is grown once
// up front with a huge-page hint, so that first touches fault per 2 MiB.
void prepareHeapForLargeImages() {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_ARENA_MAX, 1);
    constexpr size_t kBlock = 16 << 20, kBlocks = 24;  // 384 MiB of address space, not of memory
    std::vector<void*> blocks;
    for (size_t i = 0; i < kBlocks; ++i) {
        void* block = std::malloc(kBlock);
        if (!block) break;
        engine::adviseHugePages(block, kBlock);
        blocks.push_back(block);
    }
    for (void* block : blocks) std::free(block);
}

int main(int argc, char** argv) {
    prepareHeapForLargeImages();
    RenderOptions options;
    try {
        options = parseOptions(argc, argv);
    } catch (const cli::UsageError& e) {
        std::fprintf(stderr, "reflect-render: %s\n", e.what());
        return 2;
    }
    if (options.help) {
        std::fputs(usageText().c_str(), stdout);
        return 0;
    }
    if (options.version) {
        std::printf("reflect-render %s\n", REFLECT_VERSION);
        return 0;
    }
    cli::exitCleanlyOnInterrupt("reflect-render");
    try {
        return options.raytrace && !options.listVariants ? renderRayTraced(options) : run(options);
    } catch (const cli::UsageError& e) {
        std::fprintf(stderr, "reflect-render: %s\n", e.what());
        return 2;
    } catch (const engine::TransientError& e) {
        std::fprintf(stderr, "reflect-render: %s\n", e.what());
        return 4;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "reflect-render: out of memory\n");
        return 4;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "reflect-render: %s\n", e.what());
        return 1;
    }
}
