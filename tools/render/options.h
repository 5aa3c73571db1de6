#pragma once
// The render tool's command line: the options it shares with the viewer
// (tools/common/scene_options.h) and those of an image on disk.

#include <string>

#include "common/cli_values.h"
#include "common/scene_options.h"

struct RenderOptions {
    cli::SceneOptions scene;
    std::string output;           // empty: <scene name>.png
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
const std::string& usageText();
