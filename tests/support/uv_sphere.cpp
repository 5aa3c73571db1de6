#include "uv_sphere.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace test {

TriangleList uvSphere(uint32_t segments, uint32_t rings) {
    TriangleList sphere;
    for (uint32_t r = 0; r <= rings; ++r)
        for (uint32_t s = 0; s <= segments; ++s) {
            const float theta = glm::pi<float>() * float(r) / float(rings);
            const float phi = glm::two_pi<float>() * float(s) / float(segments);
            engine::Vertex v;
            v.position = {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
            v.normal = v.position;
            v.tangent = {std::cos(phi), 0.0f, -std::sin(phi), 1.0f};
            v.uv0 = {float(s) / float(segments), float(r) / float(rings)};
            sphere.vertices.push_back(v);
        }
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
            if (r > 0) sphere.indices.insert(sphere.indices.end(), {a, b, a + 1});
            if (r + 1 < rings) sphere.indices.insert(sphere.indices.end(), {a + 1, b, b + 1});
        }
    return sphere;
}

}  // namespace test
