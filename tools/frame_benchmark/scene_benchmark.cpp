#include "scene_benchmark.h"

#include <chrono>
#include <memory>
#include <vector>

#include "common/scene_opening.h"
#include "common/scene_view.h"
#include "gpu_stopwatch.h"
#include "process_memory.h"
#include "reflect/image/image_io.h"
#include "reflect/output/headless.h"
#include "reflect/output/readback.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/reference_pass.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/animate.h"
#include "reflect/scene/levels_of_detail.h"
#include "reflect/vulkan/fenced_commands.h"

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Milliseconds since `mark`, which moves on to now.
double lap(Clock::time_point& mark) {
    const double ms = millisecondsSince(mark);
    mark = Clock::now();
    return ms;
}

// Submits what was recorded and waits for the fence: the milliseconds between.
double submitAndWait(engine::FencedCommands& commands) {
    const auto start = Clock::now();
    commands.submit();
    commands.wait();
    return millisecondsSince(start);
}

// Triangles a full view of the scene draws: every primitive of every instance.
size_t triangleCount(const engine::Scene& scene) {
    size_t triangles = 0;
    for (const engine::MeshInstance& instance : scene.meshInstances)
        for (const engine::Primitive& primitive : scene.meshes[instance.mesh].primitives)
            triangles += primitive.indexCount / 3;
    return triangles;
}

struct Samples {
    std::vector<double> cpuRecord, frame, gpuFrame, gpuDeform, gpuProbes, gpuMain, gpuPost, gpuOther;
    std::vector<double> readback, gpuReadback;
    std::vector<double> referenceConstant, referenceCapture, referenceNaive, referenceFrame;
};

}  // namespace

SceneFigures benchmarkScene(const engine::Context& context, const BenchmarkScene& source, const RunSettings& run) {
    SceneFigures figures;
    figures.name = source.name;
    const std::optional<ResidentMemory> memoryBefore = residentMemory();
    figures.peakSinceStart = !resetPeakResidentMemory();

    const auto start = Clock::now();
    auto mark = start;
    engine::Scene scene = source.load();
    figures.loadMs = lap(mark);
    figures.triangles = triangleCount(scene);
    if (run.detailPixels > 0.0f) engine::addLevelsOfDetail(scene);

    const VkSampleCountFlagBits samples = engine::supportedSampleCount(context, run.antiAliasing.samples);
    engine::Renderer renderer(context, samples);
    if (!source.panorama.empty()) renderer.setPanorama(engine::readRadianceImage(source.panorama));
    const engine::PostFilter filter = run.antiAliasing.fxaa                  ? engine::PostFilter::Fxaa
                                      : run.antiAliasing.supersampling > 1 ? engine::PostFilter::Supersample
                                                                           : engine::PostFilter::None;
    const engine::RenderTarget target(context, run.width, run.height, samples, filter,
                                      run.antiAliasing.supersampling);
    figures.rendererMs = lap(mark);

    const engine::View view = cli::chooseView(cli::SceneOptions{}, scene, float(run.width) / float(run.height));
    const std::unique_ptr<engine::LiveScene> live = cli::uploadScene(
        context, std::move(scene), engine::GpuSceneOptions{.deformation = run.deformation}, engine::ProbeOptions{});
    figures.probes = live->probeCount();
    figures.probeSize = live->probeSize();
    figures.uploadMs = lap(mark);
    engine::RenderSettings settings;
    settings.levelOfDetailPixels = run.detailPixels;
    renderer.warmUp(*live, settings, {filter, run.width, run.height, run.antiAliasing.supersampling});
    figures.warmMs = lap(mark);
    engine::renderToPixels(context, renderer, *live, target, view, settings);
    figures.renderMs = lap(mark);
    figures.firstFrameMs = millisecondsSince(start);

    engine::ReferencePass reference(context, *live);
    const engine::RenderTarget referenceTarget(context, run.width, run.height, VK_SAMPLE_COUNT_1_BIT);
    engine::Readback readback(context, run.width, run.height);
    const GpuStopwatch stopwatch(context, 3);
    engine::FencedCommands commands(context);

    // The reference's shaders are compiled at their first draws, outside
    // the measured frames, as the renderer's were by warmUp.
    for (auto shading : {engine::ReferencePass::Shading::Constant, engine::ReferencePass::Shading::Naive}) {
        VkCommandBuffer cmd = commands.begin();
        reference.recordMain(cmd, referenceTarget, view, shading);
        submitAndWait(commands);
    }

    Samples s;
    for (uint32_t frame = 0; frame < run.frames; ++frame) {
        const uint32_t slot = frame % engine::Renderer::kFramesInFlight;
        if (source.animated) engine::animateScene(live->scene(), float(frame) / 30.0f);
        VkCommandBuffer cmd = commands.begin();
        const auto recording = Clock::now();
        stopwatch.reset(cmd);
        stopwatch.mark(cmd, 0);
        renderer.record(cmd, slot, target, *live, view, settings);
        stopwatch.mark(cmd, 1);
        s.cpuRecord.push_back(millisecondsSince(recording));
        s.frame.push_back(submitAndWait(commands));
        const double gpuFrame = stopwatch.intervalsMs()[0];
        s.gpuFrame.push_back(gpuFrame);
        if (const std::optional<engine::FrameTimings> timings = renderer.timings(slot)) {
            s.gpuDeform.push_back(timings->deformMs);
            s.gpuProbes.push_back(timings->probeMs);
            s.gpuMain.push_back(timings->mainMs);
            s.gpuPost.push_back(timings->postMs);
            s.gpuOther.push_back(gpuFrame - timings->deformMs - timings->probeMs - timings->mainMs - timings->postMs);
        }

        cmd = commands.begin();
        stopwatch.reset(cmd);
        stopwatch.mark(cmd, 0);
        readback.record(cmd, target.color().handle());
        stopwatch.mark(cmd, 1);
        s.readback.push_back(submitAndWait(commands));
        s.gpuReadback.push_back(stopwatch.intervalsMs()[0]);

        cmd = commands.begin();
        stopwatch.reset(cmd);
        stopwatch.mark(cmd, 0);
        reference.recordMain(cmd, referenceTarget, view, engine::ReferencePass::Shading::Constant);
        stopwatch.mark(cmd, 1);
        submitAndWait(commands);
        s.referenceConstant.push_back(stopwatch.intervalsMs()[0]);

        // The naive frame: every probe's capture, then the main pass reflecting them.
        cmd = commands.begin();
        stopwatch.reset(cmd);
        stopwatch.mark(cmd, 0);
        reference.recordCaptures(cmd);
        stopwatch.mark(cmd, 1);
        reference.recordMain(cmd, referenceTarget, view, engine::ReferencePass::Shading::Naive);
        stopwatch.mark(cmd, 2);
        s.referenceFrame.push_back(submitAndWait(commands));
        const std::vector<double> phases = stopwatch.intervalsMs();
        s.referenceCapture.push_back(phases[0]);
        s.referenceNaive.push_back(phases[1]);
    }

    figures.cpuRecordMs = median(s.cpuRecord);
    figures.frameMs = median(s.frame);
    figures.gpuFrameMs = median(s.gpuFrame);
    figures.gpuDeformMs = median(s.gpuDeform);
    figures.gpuProbesMs = median(s.gpuProbes);
    figures.gpuMainMs = median(s.gpuMain);
    figures.gpuPostMs = median(s.gpuPost);
    figures.gpuOtherMs = median(s.gpuOther);
    figures.readbackMs = median(s.readback);
    figures.gpuReadbackMs = median(s.gpuReadback);
    figures.referenceConstantMs = median(s.referenceConstant);
    figures.referenceCaptureMs = median(s.referenceCapture);
    figures.referenceNaiveMs = median(s.referenceNaive);
    figures.referenceFrameMs = median(s.referenceFrame);
    std::vector<double> referenceGpu;
    for (size_t i = 0; i < s.referenceCapture.size(); ++i) referenceGpu.push_back(s.referenceCapture[i] + s.referenceNaive[i]);
    figures.referenceFrameGpuMs = median(referenceGpu);

    if (!run.images.empty()) {
        engine::writeImage(run.images / (source.name + ".png"), readback.pixels());
        engine::Readback referencePixels(context, run.width, run.height);
        VkCommandBuffer cmd = commands.begin();
        referencePixels.record(cmd, referenceTarget.color().handle());
        submitAndWait(commands);
        engine::writeImage(run.images / (source.name + "-reference.png"), referencePixels.pixels());
    }

    if (const std::optional<ResidentMemory> after = residentMemory()) {
        figures.peakResidentMb = after->peakMb;
        if (memoryBefore) figures.residentGrowthMb = after->currentMb - memoryBefore->currentMb;
    }
    return figures;
}
