#include "analytic_scenes.h"

#include <cmath>

namespace test {
namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

glm::vec3 panoramaDirection(float u, float v) {
    const float longitude = (u - 0.5f) * 2.0f * kPi, polar = v * kPi;
    return {std::sin(polar) * std::sin(longitude), std::cos(polar), -std::sin(polar) * std::cos(longitude)};
}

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

glm::vec3 pixelRay(const engine::View& view, uint32_t x, uint32_t y, uint32_t size) {
    const glm::mat4 inverse = glm::inverse(view.projection * view.view);
    const glm::vec2 ndc((x + 0.5f) / size * 2.0f - 1.0f, (y + 0.5f) / size * 2.0f - 1.0f);
    glm::vec4 nearPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f), farPoint = inverse * glm::vec4(ndc, 0.5f, 1.0f);
    return glm::normalize(glm::vec3(farPoint) / farPoint.w - glm::vec3(nearPoint) / nearPoint.w);
}

std::vector<engine::Vertex> sphereVertices(int rings, int segments, std::vector<uint32_t>& indices) {
    std::vector<engine::Vertex> vertices;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float polar = kPi * r / rings, azimuth = 2.0f * kPi * s / segments;
            engine::Vertex v;
            v.normal = {std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth)};
            v.position = v.normal;
            v.tangent = glm::vec4(-std::sin(azimuth), 0.0f, std::cos(azimuth), 1.0f);
            vertices.push_back(v);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
            indices.insert(indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
    return vertices;
}

}  // namespace test
