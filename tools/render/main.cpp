// render: a glTF scene in, an image out, no window.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <new>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <malloc.h>

#include <cstdlib>

#include "common/interrupts.h"
#include "common/output_pattern.h"
#include "common/scene_opening.h"
#include "common/tool_io.h"
#include "options.h"
#include "ray_traced_render.h"
#include "reference_check.h"
#include "reflect/base/error.h"
#include "reflect/base/huge_pages.h"
#include "reflect/image/image_io.h"
#include "reflect/output/headless.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/upload/gpu_scene.h"
#include "reflect/vulkan/context.h"
#include "lap_timer.h"
#include "sequence.h"
#include "shots.h"
#include "still.h"

namespace {

// The device and its pipelines, made once for every scene of the call.
struct Device {
    std::unique_ptr<engine::Context> context;
    std::unique_ptr<engine::Renderer> renderer;
    std::unique_ptr<engine::RenderTarget> target;
    double ms;
};

Device makeDevice(const RenderOptions& options) {
    auto t = Clock::now();
    engine::ContextOptions contextOptions;
    contextOptions.validation = options.scene.validate;
    contextOptions.deviceIndex = options.scene.device;
    Device d;
    d.context = std::make_unique<engine::Context>(contextOptions);
    const cli::AntiAliasingSetup aa = cli::setupOf(options.scene.antiAliasing);
    const VkSampleCountFlagBits samples = engine::supportedSampleCount(*d.context, aa.samples);
    const engine::PostFilter post = aa.fxaa                ? engine::PostFilter::Fxaa
                                    : aa.supersampling > 1 ? engine::PostFilter::Supersample
                                                           : engine::PostFilter::None;
    d.target = std::make_unique<engine::RenderTarget>(*d.context, options.scene.width, options.scene.height, samples,
                                                      post, aa.supersampling);
    d.renderer = std::make_unique<engine::Renderer>(*d.context, samples);
    // The panorama is read and turned into a cube map here too: it needs
    // nothing from the scene either.
    if (!options.scene.environment.empty())
        d.renderer->setPanorama(engine::readRadianceImage(options.scene.environment));
    d.ms = millisecondsSince(t);
    return d;
}

// Names as the file has them, but each on one line.
void printVariants(const engine::Scene& scene) {
    for (size_t i = 0; i < scene.variants.size(); ++i) {
        std::string name = scene.variants[i];
        for (char& c : name)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
        std::printf("%zu: %s\n", i, name.c_str());
    }
}

// Output problems are found before the work, not after it: every frame's
// of this scene through this camera.
void requireOutputs(const RenderOptions& options, const std::filesystem::path& scenePath, const ShotCamera& camera) {
    if (!options.frames.empty()) return requireSequenceOutputs(options, scenePath, camera);
    cli::requireWritableImage(shotPath(outputPattern(options), scenePath, camera));
    for (const std::string& dump : {options.dumpProbe, options.dumpEnvironment})
        if (!dump.empty()) cli::requireWritableImage(dump);
}

// With --camera all, a scene's cameras are known once it is loaded; what does
// not depend on them (the folders, unless they hold {camera}, and the
// formats) is checked for every scene before any work all the same.
void requireOutputsOfAnyCamera(const RenderOptions& options, const std::filesystem::path& scenePath) {
    const auto folderNamesTheCamera = [](const std::string& pattern) {
        return cli::namesPlaceholder(std::filesystem::path(pattern).parent_path().string(), "camera");
    };
    if (folderNamesTheCamera(outputPattern(options)) || folderNamesTheCamera(options.video)) return;
    requireOutputs(options, scenePath, ShotCamera{"camera0", 0});
}

// Several inputs of one name would write the same files.
void requireDistinctNames(const std::vector<std::filesystem::path>& scenes) {
    std::set<std::string> names;
    for (const std::filesystem::path& scene : scenes)
        if (!names.insert(scene.stem().string()).second)
            throw cli::UsageError("two scenes are named " + scene.stem().string() +
                                  ", so {scene} would give them the same files");
}

// What a call has done so far, over all its scenes.
struct RunTotals {
    size_t rendered = 0, skipped = 0;  // sequence frames
    ProbeFaceCount probeFaces;
    double setUpMs = 0.0;
    int status = 0;  // the worst --reference result
};

// One scene of the call: loaded, each camera's frames (`pending`, with
// --camera all those still to render are found once the cameras are known)
// rendered, then released. The device is waited for only when there is
// something to render.
void renderScene(const RenderOptions& options, const std::filesystem::path& scenePath,
                 const std::vector<uint32_t>& pending, std::future<Device>& deviceReady, std::optional<Device>& device,
                 RunTotals& totals) {
    const bool sequence = !options.frames.empty();
    auto t = Clock::now();
    SetUpTimes times{};
    engine::Scene scene = cli::readScene(scenePath, options.scene.sceneIndex, options.scene.confineFiles);
    times.loadMs = millisecondsSince(t);
    if (options.listVariants) return printVariants(scene);
    cli::applyVariant(scene, scenePath, options.scene.variant);
    const int animation = cli::chooseAnimation(scene, scenePath, options.scene.animation);
    const std::vector<ShotCamera> cameras = sceneCameras(options, scene);
    std::vector<std::vector<uint32_t>> frames(cameras.size(), pending);
    size_t framesHere = 0;
    for (size_t c = 0; c < cameras.size() && options.allCameras; ++c) {
        requireOutputs(options, scenePath, cameras[c]);
        if (sequence) frames[c] = framesToRender(options, scenePath, cameras[c]);
    }
    for (const std::vector<uint32_t>& cameraFrames : frames) {
        framesHere += cameraFrames.size();
        totals.skipped += options.frames.size() - cameraFrames.size();
    }
    if (sequence && framesHere == 0) return;
    // Framed at rest, so that a turntable's framing is the same in every
    // frame and every chunk.
    const engine::Bounds restBounds = scene.bounds;

    if (!device) device = deviceReady.get();
    times.deviceMs = device->ms;
    times.waitMs = millisecondsSince(t);
    const ShotDevice gpu{*device->context, *device->renderer, *device->target};
    const std::unique_ptr<engine::LiveScene> liveScene =
        cli::uploadScene(gpu.context, std::move(scene), options.scene.upload, options.scene.probes);
    times.uploadMs = millisecondsSince(t);
    gpu.renderer.warmUp(
        *liveScene, options.scene.settings,
        {gpu.target.postFilter(), options.scene.width, options.scene.height, gpu.target.supersampling()});
    times.warmMs = millisecondsSince(t);
    totals.setUpMs += times.loadMs + times.waitMs + times.uploadMs + times.warmMs;

    for (size_t c = 0; c < cameras.size(); ++c) {
        const Shot shot{scenePath, cameras[c], restBounds, animation};
        if (!sequence) {
            totals.status = std::max(totals.status, renderStill(options, shot, gpu, *liveScene, times));
            continue;
        }
        const ProbeFaceCount faces = renderSequence(options, shot, frames[c], gpu, *liveScene);
        totals.probeFaces.captured += faces.captured;
        totals.probeFaces.shown += faces.shown;
        totals.rendered += frames[c].size();
    }
}

int run(const RenderOptions& options) {
    namespace fs = std::filesystem;
    const bool sequence = !options.frames.empty();
    const std::vector<fs::path> scenes = inputScenes(options);
    requireDistinctNames(scenes);
    // With --camera all, the cameras (and their files) are known once each
    // scene is loaded; otherwise every file is checked now, and a sequence
    // whose frames all exist ends before any set-up.
    const ShotCamera requested = requestedCamera(options);
    std::vector<std::vector<uint32_t>> pending(scenes.size());
    size_t pendingFrames = 0;
    if (options.allCameras)
        for (const fs::path& scene : scenes) requireOutputsOfAnyCamera(options, scene);
    if (!options.allCameras) {
        for (size_t i = 0; i < scenes.size(); ++i) {
            requireOutputs(options, scenes[i], requested);
            if (sequence) pendingFrames += (pending[i] = framesToRender(options, scenes[i], requested)).size();
        }
        if (!sequence) requireReadableReference(options, shotPath(outputPattern(options), scenes[0], requested));
        if (sequence && pendingFrames == 0) {
            std::printf("0 frame(s) rendered, %zu skipped\n", options.frames.size() * scenes.size());
            return 0;
        }
    }

    const auto start = Clock::now();
    // The device and its pipelines need nothing from the scene: they are made
    // on a second thread while this one loads and decodes the first.
    std::future<Device> deviceReady = std::async(std::launch::async, [&] { return makeDevice(options); });
    std::optional<Device> device;
    RunTotals totals;
    for (size_t i = 0; i < scenes.size(); ++i) {
        if (sequence && !options.allCameras && pending[i].empty()) {
            totals.skipped += options.frames.size();  // nothing to load
            continue;
        }
        renderScene(options, scenes[i], pending[i], deviceReady, device, totals);
        if (options.listVariants) return 0;
    }
    if (sequence) {
        const double totalMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::printf(
            "%zu frame(s) rendered, %zu skipped, %ux%u on %s | set-up %.0f ms, total %.0f ms | "
            "probe faces captured %llu of %llu\n",
            totals.rendered, totals.skipped, options.scene.width, options.scene.height,
            device ? device->context->deviceName().c_str() : "no device", totals.setUpMs, totalMs,
            static_cast<unsigned long long>(totals.probeFaces.captured),
            static_cast<unsigned long long>(totals.probeFaces.shown));
    }
    if (!device) return 0;  // every frame existed
    const int validation = cli::validationExitStatus(*device->context, options.scene.validate, "reflect-render");
    return validation != 0 ? validation : totals.status;
}

}  // namespace

// Touching fresh memory costs a page fault per 4 KiB, which on virtual
// machines is expensive, and a render of a textured model touches hundreds
// of megabytes (decoded images, their decoders' buffers, device memory, which
// lavapipe takes from malloc). So: blocks up to 32 MiB come from the heap and
// stay there once freed, for reuse by all threads; and the heap is grown once
// up front with a huge-page hint, so that first touches fault per 2 MiB.
// Two arenas: with one, the threads that make pipelines and lavapipe's queue
// thread (their shader compilers allocate constantly) queued on its lock,
// and a futex costs much on virtual machines (the default scene's warm-up
// took 820 ms against 650); glibc's default, eight per core, would keep more
// freed memory apart. Only the main arena gets the head start below: the
// threads that draw the other fault fresh 4 KiB pages.
void prepareHeapForLargeImages() {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_ARENA_MAX, 2);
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
