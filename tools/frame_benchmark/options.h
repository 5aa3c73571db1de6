#pragma once
// reflect-frame-benchmark's command line.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/anti_aliasing.h"
#include "common/cli_values.h"
#include "reflect/upload/gpu_scene.h"

struct BenchmarkOptions {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t frames = 30;
    cli::AntiAliasing antiAliasing = cli::AntiAliasing::Fxaa;  // the viewer's default
    std::vector<std::string> scenes;  // in the order of sceneNames(), each once
    engine::DeformationStage deformation = engine::DeformationStage::ComputePass;
    float detailPixels = 0.0f;        // levels of detail: engine::RenderSettings::levelOfDetailPixels
    std::filesystem::path json;       // empty: no JSON
    std::filesystem::path images;     // empty: no images
    std::filesystem::path assets;     // the shared assets folder (the helmet and its panorama)
    bool validate = false;
    bool help = false;
};

// Every scene the benchmark knows, in the order they run.
const std::vector<std::string>& sceneNames();

// Throws cli::UsageError for anything it cannot make sense of.
BenchmarkOptions parseOptions(int argc, char** argv);
const std::string& usageText();
