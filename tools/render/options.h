#pragma once
// The render tool's command line: the options it shares with the viewer
// (tools/common/scene_options.h) and those of an image on disk.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/cli_values.h"
#include "common/scene_options.h"

struct RenderOptions {
    cli::SceneOptions scene;
    std::string output;            // a pattern (common/output_pattern.h); empty: {scene}.png, or {scene}_{frame:04}.png
    std::vector<uint32_t> frames;  // --frames: a sequence, frame n at n / fps; empty: one image
    double fps = 30.0;
    bool skipExisting = false;    // leave out frames whose file exists
    bool jsonProgress = false;    // a sequence's progress lines as JSON
    std::string dumpProbe;        // where to write the first probe's faces as a cross; empty: nowhere
    std::string dumpEnvironment;  // likewise for the static environment
    bool listVariants = false;    // print the scene's material variants and exit
    bool raytrace = false;        // the ray-traced reference instead of the raster path
    uint32_t samplesPerPixel = 16;
    uint32_t bounces = 4;
    uint32_t seed = 1;
    std::string reference;           // an image to compare the output with; empty: none
    double referenceThreshold = 2.0;  // the largest RMSE (8-bit units) that passes
    bool help = false;
    bool version = false;
};

// Throws cli::UsageError for anything it cannot make sense of.
RenderOptions parseOptions(int argc, char** argv);

// The file frame `frame` is written to: --output's pattern, or its default,
// with the scene file's name and the camera's ("camera0", ... for --camera
// N, "view" for --eye, "default" for the tool's own choice).
std::filesystem::path outputPath(const RenderOptions& options, const std::filesystem::path& scenePath,
                                 uint32_t frame = 0);
const std::string& usageText();
