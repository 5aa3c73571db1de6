#pragma once
// A unit UV sphere around the origin, as the default scene's spheres are made.

#include <cstdint>
#include <vector>

#include "reflect/scene/scene.h"

namespace test {

struct TriangleList {
    std::vector<engine::Vertex> vertices;
    std::vector<uint32_t> indices;  // counting from the first vertex, counter-clockwise seen from outside
};

// `segments` around +Y, `rings` from pole to pole: 2 * segments * (rings - 1)
// triangles (64 x 32: 3968). Normals point out; u runs around, v down.
TriangleList uvSphere(uint32_t segments, uint32_t rings);

}  // namespace test
