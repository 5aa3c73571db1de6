// Static environments: the cube-map face table, a panorama seen as the
// background in every direction, and a mirror sphere reflecting it where the
// reflected ray points.

#include <cmath>

#include <gtest/gtest.h>

#include "engine/camera.h"
#include "engine/environment_map.h"
#include "scene_builder.h"
#include "test_support.h"

namespace {

constexpr float kPi = 3.14159265358979f;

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

TEST(Environment, CubeFaceTableMatchesTheSpecificationsFaceSelection) {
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

// The direction a panorama texel looks along, by the documented convention
// (centre toward -Z, +X a quarter turn right, top row up).
glm::vec3 panoramaDirection(float u, float v) {
    const float longitude = (u - 0.5f) * 2.0f * kPi, polar = v * kPi;
    return {std::sin(polar) * std::sin(longitude), std::cos(polar), -std::sin(polar) * std::cos(longitude)};
}

// Every direction painted as its own colour, d * 0.5 + 0.5, in linear light
// (stored as sRGB bytes).
glm::vec3 directionColour(const glm::vec3& d) { return glm::normalize(d) * 0.5f + 0.5f; }

engine::Image directionPanorama(uint32_t width) {
    const uint32_t height = width / 2;
    engine::Image image{"directions", width, height, {}};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            glm::vec3 c = directionColour(panoramaDirection((x + 0.5f) / width, (y + 0.5f) / height));
            for (int i = 0; i < 3; ++i) {
                float s = c[i] <= 0.0031308f ? c[i] * 12.92f : 1.055f * std::pow(c[i], 1.0f / 2.4f) - 0.055f;
                image.rgba8.push_back(uint8_t(std::lround(s * 255.0f)));
            }
            image.rgba8.push_back(255);
        }
    return image;
}

test::RenderRequest environmentOnly(uint32_t size) {
    test::RenderRequest r;
    r.width = r.height = size;
    r.settings.tonemap = engine::Tonemap::None;
    r.panorama = directionPanorama(1024);
    return r;
}

// The world direction through pixel (x, y) of a view.
glm::vec3 pixelRay(const engine::View& view, uint32_t x, uint32_t y, uint32_t size) {
    const glm::mat4 inverse = glm::inverse(view.projection * view.view);
    const glm::vec2 ndc((x + 0.5f) / size * 2.0f - 1.0f, (y + 0.5f) / size * 2.0f - 1.0f);
    glm::vec4 nearPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f), farPoint = inverse * glm::vec4(ndc, 0.5f, 1.0f);
    return glm::normalize(glm::vec3(farPoint) / farPoint.w - glm::vec3(nearPoint) / nearPoint.w);
}

TEST(Environment, PanoramaBackgroundShowsEachDirectionsOwnColour) {
    // Looking along all six axes with a wide lens: every pixel shows the
    // colour of the direction it looks along. A mirrored or turned cube face,
    // or a panorama read the wrong way round, shows up at once.
    const uint32_t size = 32;
    const test::RenderRequest request = environmentOnly(size);
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& axis : axes) {
        const glm::vec3 up = std::abs(axis.y) > 0.5f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
        const engine::View view = engine::viewLookAt({0, 0, 0}, axis, up, glm::radians(70.0f), 1.0f, 0.1f);
        const engine::Pixels p = test::render(engine::Scene{}, view, request);
        for (uint32_t y = 2; y < size; y += 7)
            for (uint32_t x = 2; x < size; x += 7) {
                const glm::vec3 expected = directionColour(pixelRay(view, x, y, size));
                const glm::vec3 actual = test::pixelLinear(p, x, y);
                ASSERT_LT(glm::length(actual - expected), 0.04f)
                    << "looking along " << axis.x << "," << axis.y << "," << axis.z << " at pixel " << x << "," << y;
            }
    }
}

// A unit sphere, finely tessellated, with smooth normals.
std::vector<engine::Vertex> sphereVertices(int rings, int segments, std::vector<uint32_t>& indices) {
    std::vector<engine::Vertex> vertices;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float polar = kPi * r / rings, azimuth = 2.0f * kPi * s / segments;
            engine::Vertex v;
            v.normal = {std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth)};
            v.position = v.normal;
            vertices.push_back(v);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
            indices.insert(indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
    return vertices;
}

TEST(Environment, MirrorSphereReflectsWhereTheReflectedRayPoints) {
    // Seen straight on (orthographically, along -Z), the point (x, y, z) of a
    // unit mirror sphere has normal n = (x, y, z) and reflects the direction
    // r = 2 (n . v) n - v with v = +Z: its colour is that direction's.
    test::SceneBuilder b;
    engine::Material mirror;
    mirror.metallicFactor = 1.0f;
    mirror.roughnessFactor = 0.0f;
    std::vector<uint32_t> indices;
    std::vector<engine::Vertex> vertices = sphereVertices(96, 192, indices);
    b.addMesh(vertices, indices, b.addMaterial(mirror));
    b.addNoLight();
    const uint32_t size = 64;
    engine::View view = engine::viewLookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.5f, 1.0f, 0.1f, 10.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(1.0f, 1.0f, 0.1f, 10.0f);
    test::RenderRequest request = environmentOnly(size);
    const engine::Pixels p = test::render(b.build(), view, request);
    engine::writeImage(test::outputDir("environment_mirror_sphere") / "mirror_sphere.png", p);
    int checked = 0;
    for (uint32_t py = 4; py < size; py += 6)
        for (uint32_t px = 4; px < size; px += 6) {
            const float x = (px + 0.5f) / size * 2.0f - 1.0f, y = 1.0f - (py + 0.5f) / size * 2.0f;
            if (x * x + y * y > 0.6f) continue;  // near the rim the reflection changes too fast per pixel
            const glm::vec3 n(x, y, std::sqrt(1.0f - x * x - y * y));
            const glm::vec3 r = 2.0f * n.z * n - glm::vec3(0, 0, 1);
            const glm::vec3 expected = directionColour(r);
            const glm::vec3 actual = test::pixelLinear(p, px, py);
            // A mirror (f0 = 1) reflects all but the environment-BRDF fit's few percent.
            EXPECT_LT(glm::length(actual - expected), 0.06f) << "pixel " << px << "," << py;
            ++checked;
        }
    EXPECT_GT(checked, 40);
}

}  // namespace
