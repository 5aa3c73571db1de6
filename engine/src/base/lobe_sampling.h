#pragma once
// What sampling a lobe about a normal takes: an orthonormal basis around a
// unit vector (Duff et al. 2017), and the Van der Corput radical inverse of
// Hammersley points.

#include <cmath>
#include <cstdint>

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

// i's bits mirrored about the binary point: [0, 1).
inline float radicalInverse(uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10f;
}

}  // namespace engine
