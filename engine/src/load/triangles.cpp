#include "load/triangles.h"

#include <cmath>

#include <tiny_gltf.h>

namespace engine::gltf {

std::vector<uint32_t> toTriangleList(int mode, std::vector<uint32_t> sequence) {
    const size_t n = sequence.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        sequence.resize(n - n % 3);
        return sequence;
    }
    std::vector<uint32_t> list;
    if (n < 3) return list;
    list.reserve((n - 2) * 3);
    for (size_t i = 0; i + 2 < n; ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // Every other strip triangle swaps two vertices to keep the winding.
            const bool odd = i % 2 == 1;
            list.insert(list.end(), {sequence[i], sequence[odd ? i + 2 : i + 1], sequence[odd ? i + 1 : i + 2]});
        } else {
            list.insert(list.end(), {sequence[i + 1], sequence[i + 2], sequence[0]});
        }
    }
    return list;
}

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // In double: the float cross product of a tiny triangle underflows to zero.
    const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    const double length = glm::length(n);
    if (!(length > 0.0) || !std::isfinite(length)) return {0.0f, 0.0f, 1.0f};
    return glm::vec3(n / length);
}

}  // namespace engine::gltf
