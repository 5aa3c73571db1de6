#pragma once
// An orthonormal basis around a unit vector (Duff et al. 2017, without the
// branch's discontinuity): for sampling lobes about a normal.

#include <cmath>

#include <glm/glm.hpp>

namespace engine {

// Columns: a tangent, a bitangent and n itself.
inline glm::mat3 basisAround(const glm::vec3& n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return glm::mat3(glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x),
                     glm::vec3(b, sign + n.y * n.y * a, -n.y), n);
}

}  // namespace engine
