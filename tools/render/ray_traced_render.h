#pragma once
// reflect-render --raytrace: the scene through the ray-traced reference
// (engine::rayTrace), with no Vulkan device at all.

#include "options.h"

int renderRayTraced(const RenderOptions& options);
