#pragma once
// The benchmark's results: a table for a person on stdout, and every figure
// as JSON for tracking.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "figures.h"

struct RunInfo {
    std::string device;
    uint32_t width = 0, height = 0;
    uint32_t frames = 0;
    uint32_t samples = 1;  // the renderer's, as the device allows
    std::string antiAliasing;  // --aa's name
};

// One scene's figures beside its reference, and their ratios.
void printScene(FILE* to, const SceneFigures& figures);
// One line per scene: the headline figures and ratios.
void printSummary(FILE* to, const std::vector<SceneFigures>& scenes);

// Scenes that did not run, each with why.
using SkippedScenes = std::vector<std::pair<std::string, std::string>>;

// Throws engine::Error when the file cannot be written.
void writeJson(const std::filesystem::path& path, const RunInfo& run, const std::vector<SceneFigures>& scenes,
               const SkippedScenes& skipped);
