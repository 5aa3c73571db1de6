#pragma once
// A grid of kGridCells x kGridCells squares over [0, 1]^2 in z = 0, each split
// in two counter-clockwise triangles, whose normals and UVs are functions of
// the position: the compressed-data tests encode it, decode it and check
// every vertex on its own.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace test {

constexpr int kGridCells = 6;

inline glm::vec3 gridNormalAt(glm::vec3 p) { return glm::normalize(glm::vec3(p.x - 0.5f, p.y - 0.5f, 1.0f)); }
inline glm::vec2 gridUvAt(glm::vec3 p) { return {p.x, 1.0f - p.y}; }

inline std::vector<glm::vec3> gridCorners() {
    std::vector<glm::vec3> corners;
    for (int y = 0; y <= kGridCells; ++y)
        for (int x = 0; x <= kGridCells; ++x) corners.emplace_back(float(x) / kGridCells, float(y) / kGridCells, 0.0f);
    return corners;
}

inline std::vector<uint32_t> gridIndices() {
    std::vector<uint32_t> indices;
    const auto at = [](int x, int y) { return uint32_t(y * (kGridCells + 1) + x); };
    for (int y = 0; y < kGridCells; ++y)
        for (int x = 0; x < kGridCells; ++x)
            for (uint32_t i : {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y), at(x + 1, y + 1), at(x, y + 1)})
                indices.push_back(i);
    return indices;
}

}  // namespace test
