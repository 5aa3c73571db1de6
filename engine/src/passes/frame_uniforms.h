#pragma once
// A pass's FrameUniforms: its camera, the lights, the static environment's
// irradiance and how the result is displayed.

#include <array>

#include <glm/glm.hpp>

#include "reflect/scene/camera.h"
#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"
#include "upload/shader_types.h"

namespace engine {

struct EnvironmentLight {
    const std::array<glm::vec3, 9>* irradiance;  // spherical harmonics of the static environment
    float scale;                                 // on its radiance: 0 when the environment is off
};

// `view` is the pass's camera; `lightingView` places the key light of a
// scene without lights (the main camera's, so that probes see the same
// light). A capture keeps scene-linear radiance: no exposure, tone mapping
// or debug view.
gpu::FrameUniforms frameUniforms(const Scene& scene, const View& view, const View& lightingView,
                                 const RenderSettings& settings, const EnvironmentLight& environment, bool capture);

}  // namespace engine
