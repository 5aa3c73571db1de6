#pragma once
// The sky gradient's radiance, as the shaders compute it, and its diffuse
// irradiance as nine spherical-harmonic coefficients.

#include <array>

#include <glm/glm.hpp>

#include "engine/render_settings.h"

namespace engine {

glm::vec3 skyRadiance(const SkyGradient& sky, const glm::vec3& direction);

// Coefficients of the polynomial basis {1, y, z, x, xy, yz, 3z^2-1, xz,
// x^2-y^2} (the order of shaders/include/environment.glsl) whose sum is the
// cosine-convolved radiance divided by pi.
std::array<glm::vec3, 9> irradianceCoefficients(const SkyGradient& sky);

}  // namespace engine
