// The cube-map face table (engine::cubeFaceBasis and what is built on it):
// every lookup direction lands on the face and texel the Vulkan
// specification says, and each face's camera sees its texels' directions.

#include <cmath>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reflect/environment/environment_map.h"

namespace {

// The Vulkan specification's face selection, written out on its own: the
// face and (s, t) a lookup along d lands on.
void selectFace(const glm::vec3& d, int& face, float& s, float& t) {
    const glm::vec3 a = glm::abs(d);
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x > 0 ? 0 : 1;
        sc = d.x > 0 ? -d.z : d.z;
        tc = -d.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y > 0 ? 2 : 3;
        sc = d.x;
        tc = d.y > 0 ? d.z : -d.z;
        ma = a.y;
    } else {
        face = d.z > 0 ? 4 : 5;
        sc = d.z > 0 ? d.x : -d.x;
        tc = -d.y;
        ma = a.z;
    }
    s = 0.5f * (sc / ma + 1.0f);
    t = 0.5f * (tc / ma + 1.0f);
}

TEST(CubeFaces, TableMatchesTheSpecificationsFaceSelection) {
    for (int face = 0; face < 6; ++face)
        for (float s : {0.1f, 0.5f, 0.8f})
            for (float t : {0.2f, 0.5f, 0.9f}) {
                int selected;
                float ss, tt;
                selectFace(engine::cubeDirection(face, s, t), selected, ss, tt);
                EXPECT_EQ(selected, face);
                EXPECT_NEAR(ss, s, 1e-5f) << "face " << face;
                EXPECT_NEAR(tt, t, 1e-5f) << "face " << face;
            }
}

glm::vec3 texelDirection(int face, float x, float y, uint32_t size) {
    return engine::cubeDirection(face, (x + 0.5f) / size, (y + 0.5f) / size);
}

TEST(CubeFaces, EachFaceCameraSeesItsTexelsDirections) {
    // The camera of each face, through its projection, sees at pixel (x, y)
    // exactly the direction the cube-map lookup maps to that texel.
    const uint32_t n = 16;
    for (int face = 0; face < 6; ++face) {
        const glm::mat4 inverse = glm::inverse(engine::cubeFaceProjection(0.1f) * engine::cubeFaceView(face, {1, 2, 3}));
        for (uint32_t y = 0; y < n; y += 5)
            for (uint32_t x = 0; x < n; x += 5) {
                const glm::vec2 ndc((x + 0.5f) / n * 2.0f - 1.0f, (y + 0.5f) / n * 2.0f - 1.0f);
                const glm::vec4 a = inverse * glm::vec4(ndc, 1.0f, 1.0f), b = inverse * glm::vec4(ndc, 0.5f, 1.0f);
                const glm::vec3 seen = glm::normalize(glm::vec3(b) / b.w - glm::vec3(a) / a.w);
                const glm::vec3 expected = glm::normalize(texelDirection(face, float(x), float(y), n));
                EXPECT_LT(glm::length(seen - expected), 1e-4f) << "face " << face << " pixel " << x << "," << y;
            }
    }
}

}  // namespace
