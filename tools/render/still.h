#pragma once
// One image (no --frames): the scene posed at --time, rendered through one
// camera and written, with the probe dumps asked for, and what it cost said
// on stdout in the form reflect-benchmark reads.

#include <filesystem>

#include "options.h"
#include "shots.h"

// The set-up's costs, for the image's line.
struct SetUpTimes {
    double loadMs, deviceMs, waitMs, uploadMs, warmMs;
};

// The --reference check's status (0 without one).
int renderStill(const RenderOptions& options, const Shot& shot, const ShotDevice& device, engine::LiveScene& scene,
                const SetUpTimes& setUp);
