#pragma once
// What the benchmark measures of one scene, and the medians it reports.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

// Milliseconds unless said otherwise; per-frame figures are medians over the
// measured frames.
struct SceneFigures {
    std::string name;
    size_t triangles = 0;  // in the scene, drawn or not
    uint32_t probes = 0;
    uint32_t probeSize = 0;

    // Time to the first frame, from the start of loading to its pixels on
    // the host, and its steps.
    double firstFrameMs = 0.0;
    double loadMs = 0.0;      // read and decode, or generate
    double rendererMs = 0.0;  // Renderer, render target and panorama
    double uploadMs = 0.0;
    double warmMs = 0.0;
    double renderMs = 0.0;  // the first frame, read back

    // The renderer's frames.
    double cpuRecordMs = 0.0;   // Renderer::record on the CPU
    double frameMs = 0.0;       // submit to fence
    double gpuFrameMs = 0.0;    // all the renderer recorded
    double gpuDeformMs = 0.0;   // FrameTimings::deformMs: the deformation pass
    double gpuProbesMs = 0.0;   // FrameTimings::probeMs
    double gpuMainMs = 0.0;     // FrameTimings::mainMs
    double gpuPostMs = 0.0;     // FrameTimings::postMs: the anti-aliasing post pass
    double gpuOtherMs = 0.0;    // the rest of the renderer's frame
    double readbackMs = 0.0;    // its own submission, submit to fence
    double gpuReadbackMs = 0.0;

    // The reference (engine::ReferencePass), same draw lists, same view.
    double referenceConstantMs = 0.0;  // main pass, constant colour (GPU)
    double referenceNaiveMs = 0.0;     // main pass, naive shading (GPU)
    double referenceCaptureMs = 0.0;   // every probe's naive capture (GPU)
    double referenceFrameMs = 0.0;     // captures + naive main pass, submit to fence
    double referenceFrameGpuMs = 0.0;

    // Resident memory: the peak while the scene ran (since the start of
    // the run where the peak could not be reset), and how much more was
    // resident after its frames than before its load.
    std::optional<double> peakResidentMb;
    bool peakSinceStart = false;
    std::optional<double> residentGrowthMb;
};

// Ours over the reference's; none where the reference is zero (no probes).
std::optional<double> ratio(double ours, double reference);

double median(std::vector<double> values);
