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
    std::vector<std::string> moreScenes;  // inputs after the first, each rendered as the first is
    // A pattern (common/output_pattern.h); empty: defaultOutputPattern.
    std::string output;
    std::vector<uint32_t> frames;  // --frames (or --turntable's): a sequence, frame n at n / fps; empty: one image
    bool allCameras = false;       // --camera all: each of a scene's cameras in turn
    uint32_t turntable = 0;        // frames in one orbit of the framing camera; 0: none
    std::string video;             // a pattern ({scene}, {camera}): each sequence also as one video; empty: none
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

// Whether frames are written as images: always, but for a --video without
// --output.
bool writesImages(const RenderOptions& options);

// --output's pattern, or its default: {scene}.png, with {camera} for
// --camera all, with {frame:04} for a sequence.
std::string outputPattern(const RenderOptions& options);
const std::string& usageText();
