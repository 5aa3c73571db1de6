#pragma once
// The sky gradient's radiance, the environment of scenes without a panorama.

#include <glm/glm.hpp>

#include "reflect/scene/render_settings.h"

namespace engine {

glm::vec3 skyRadiance(const SkyGradient& sky, const glm::vec3& direction);

}  // namespace engine
