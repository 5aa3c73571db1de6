#pragma once
// Geometry as the glTF file stores it: separate attribute arrays sharing one
// index list. Every builder fills positions, normals, tangents and uvs; colors
// stays empty unless the mesh carries COLOR_0.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace scenegen {

struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    // xyz points along +u; w = +1 because every builder lays its texture out
    // unmirrored, so the bitangent cross(normal, tangent) points up the image.
    std::vector<glm::vec4> tangents;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec4> colors;
    std::vector<uint32_t> indices;  // counter-clockwise seen from the front

    uint32_t vertexCount() const { return static_cast<uint32_t>(positions.size()); }
};

}  // namespace scenegen
