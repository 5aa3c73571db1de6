#pragma once
// Triangle helpers for primitives: strips and fans to lists, face normals.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace engine::gltf {

// The triangle list that a TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN
// primitive's vertex sequence stands for, with the winding the glTF spec
// gives each triangle. A TRIANGLES list that is not a multiple of three
// loses its trailing vertices.
std::vector<uint32_t> toTriangleList(int mode, std::vector<uint32_t> sequence);

// The unit normal of the counter-clockwise triangle (a, b, c); +Z for a
// triangle without area, so no normal is ever NaN.
glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

}  // namespace engine::gltf
