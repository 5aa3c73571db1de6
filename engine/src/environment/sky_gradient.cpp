#include "environment/sky_gradient.h"

#include <cmath>

namespace engine {

glm::vec3 skyRadiance(const SkyGradient& sky, const glm::vec3& d) {
    float y = glm::clamp(d.y, -1.0f, 1.0f);
    glm::vec3 c = y >= 0.0f ? glm::mix(sky.horizon, sky.zenith, std::sqrt(y))
                            : glm::mix(sky.horizon, sky.ground, std::sqrt(-y));
    return c * sky.intensity;
}

}  // namespace engine
