#pragma once
// The ground truth the raster path's reflections are measured against: the
// same scene, camera, materials, lights, environment and display transform,
// shaded by the same formulas (the BRDF, the direct light of the punctual
// lights without shadows, the diffuse light of the static environment's
// spherical harmonics), on the CPU with Embree; only what surfaces reflect
// and transmit is traced instead of read from a cube map. Mirror
// reflections are traced exactly, glossy ones by importance-sampling the
// GGX lobe, self- and inter-reflections included, to `bounces` bounces;
// rays that escape, and those past the last bounce, read the static
// environment at full resolution. A transmissive surface passes its ray on
// (bent on entry into a volume and out of its far side, absorbed by Beer's
// law over the distance travelled inside); a blended one lets the rest of
// its ray through. Textures are sampled at their full resolution, filtered
// by the samples of each pixel rather than by mip levels.
//
// The image is a function of its inputs and `seed` alone: each pixel has its
// own random sequence, whichever thread renders it.

#include <cstdint>
#include <functional>

#include "reflect/environment/environment_map.h"
#include "reflect/image/image_io.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"

namespace engine {

struct RayTraceOptions {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t samplesPerPixel = 16;  // stratified over the pixel
    // Reflections followed per path (and total internal reflections inside
    // a volume); transmitted and blended layers are followed up to 32 in a row.
    uint32_t bounces = 4;
    uint32_t seed = 1;
    uint32_t threads = 0;  // 0: one per core
    // Called on the calling thread, now and then and once at the end, with
    // the fraction of rows done.
    std::function<void(double)> progress;
};

// `environment`: the static environment's cube at unit intensity, as the
// raster path builds it (cubeFromPanorama, or cubeFromSky of the settings'
// sky at intensity 1); the settings scale it. Debug views are the raster
// path's alone: settings.debugView is ignored.
Pixels rayTrace(const Scene& scene, const View& view, const RenderSettings& settings, const CubeFaces& environment,
                const RayTraceOptions& options);

}  // namespace engine
