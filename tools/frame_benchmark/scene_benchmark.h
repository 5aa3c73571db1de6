#pragma once
// One scene's run: loaded, uploaded and warmed up, its first frame rendered
// and read back as reflect-render does it, then frames recorded through
// Renderer::record, each submitted and waited on a fence, interleaved with
// the reference's frames so that both see the same machine load.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "common/anti_aliasing.h"
#include "figures.h"
#include "reflect/scene/scene.h"
#include "reflect/upload/gpu_scene.h"

namespace engine {
class Context;
}  // namespace engine

struct BenchmarkScene {
    std::string name;
    std::function<engine::Scene()> load;
    std::filesystem::path panorama;  // empty: the sky gradient
    // Animated: frame n poses the scene's animations at n / 30 s.
    bool animated = false;
};

struct RunSettings {
    uint32_t width = 0, height = 0;
    uint32_t frames = 0;
    cli::AntiAliasingSetup antiAliasing;
    engine::DeformationStage deformation = engine::DeformationStage::ComputePass;
    float detailPixels = 0.0f;
    std::filesystem::path images;  // empty: none written
};

SceneFigures benchmarkScene(const engine::Context& context, const BenchmarkScene& scene, const RunSettings& run);
