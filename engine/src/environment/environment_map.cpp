#include "reflect/environment/environment_map.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "environment/sky_gradient.h"
#include "reflect/scene/camera.h"

namespace engine {
namespace {

constexpr float kPi = 3.14159265358979f;

template <typename Radiance>
CubeFaces buildCube(uint32_t size, const Radiance& radiance) {
    CubeFaces cube;
    cube.size = size;
    for (int face = 0; face < 6; ++face) {
        std::vector<glm::vec4>& texels = cube.levels0[face];
        texels.resize(size_t(size) * size);
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x) {
                glm::vec3 d = glm::normalize(cubeDirection(face, (x + 0.5f) / size, (y + 0.5f) / size));
                texels[size_t(y) * size + x] = glm::vec4(radiance(d), 1.0f);
            }
    }
    return cube;
}

}  // namespace

glm::vec3 cubeDirection(int face, float s, float t) {
    const float u = 2.0f * s - 1.0f, v = 2.0f * t - 1.0f;
    switch (face) {
        case 0: return {1.0f, -v, -u};   // +X: sc = -z, tc = -y
        case 1: return {-1.0f, -v, u};   // -X: sc = +z, tc = -y
        case 2: return {u, 1.0f, v};     // +Y: sc = +x, tc = +z
        case 3: return {u, -1.0f, -v};   // -Y: sc = +x, tc = -z
        case 4: return {u, -v, 1.0f};    // +Z: sc = +x, tc = -y
        default: return {-u, -v, -1.0f}; // -Z: sc = -x, tc = -y
    }
}

CubeFacePoint cubeFacePoint(const glm::vec3& d) {
    const glm::vec3 a = glm::abs(d);
    int face;
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0f ? 0 : 1;
        sc = d.x >= 0.0f ? -d.z : d.z;
        tc = -d.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0f ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0.0f ? d.z : -d.z;
        ma = a.y;
    } else {
        face = d.z >= 0.0f ? 4 : 5;
        sc = d.z >= 0.0f ? d.x : -d.x;
        tc = -d.y;
        ma = a.z;
    }
    return {face, sc / ma * 0.5f + 0.5f, tc / ma * 0.5f + 0.5f};
}

CubeFaceBasis cubeFaceBasis(int face) {
    // The direction of each face's centre, and the way its t grows there
    // (the derivative of cubeDirection in t); s then grows along
    // cross(direction, up), the right-hand side of a look-at camera.
    static const CubeFaceBasis table[6] = {
        {{1, 0, 0}, {0, -1, 0}},  {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
        {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}},  {{0, 0, -1}, {0, -1, 0}},
    };
    return table[face];
}

glm::mat4 cubeFaceView(int face, const glm::vec3& centre) {
    const CubeFaceBasis basis = cubeFaceBasis(face);
    return glm::lookAt(centre, centre + basis.direction, basis.up);
}

glm::mat4 cubeFaceProjection(float znear) {
    glm::mat4 p = perspectiveReverseZ(kPi / 2.0f, 1.0f, znear, 0.0f);
    p[1][1] = -p[1][1];
    return p;
}

glm::vec2 panoramaUv(const glm::vec3& direction) {
    const glm::vec3 d = glm::normalize(direction);
    const float longitude = std::atan2(d.x, -d.z);  // 0 toward -Z, +pi/2 toward +X
    return {0.5f + longitude / (2.0f * kPi), std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
}

RadianceImage radianceFromSrgb(const Image& image) {
    RadianceImage out{image.width, image.height, {}};
    out.rgba.resize(size_t(image.width) * image.height);
    for (size_t i = 0; i < out.rgba.size(); ++i) {
        const uint8_t* p = &image.rgba8[i * 4];
        out.rgba[i] = glm::vec4(srgbByteToLinear(p[0]), srgbByteToLinear(p[1]), srgbByteToLinear(p[2]), p[3] / 255.0f);
    }
    return out;
}

CubeFaces cubeFromPanorama(const RadianceImage& panorama, uint32_t size) {
    const int w = int(panorama.width), h = int(panorama.height);
    auto texel = [&](int x, int y) {
        x = ((x % w) + w) % w;  // longitude wraps
        y = std::clamp(y, 0, h - 1);
        return glm::vec3(panorama.rgba[size_t(y) * w + x]);
    };
    return buildCube(size, [&](const glm::vec3& d) {
        const glm::vec2 uv = panoramaUv(d);
        const float fx = uv.x * w - 0.5f, fy = uv.y * h - 0.5f;
        const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        const float ax = fx - x0, ay = fy - y0;
        return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax),
                        glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax), ay);
    });
}

CubeFaces cubeFromSky(const SkyGradient& sky, uint32_t size) {
    SkyGradient unit = sky;
    unit.intensity = 1.0f;  // the renderer scales the environment as it samples it
    return buildCube(size, [&](const glm::vec3& d) { return skyRadiance(unit, d); });
}

std::array<glm::vec3, 9> irradianceCoefficients(const CubeFaces& cube) {
    // Project the radiance onto the real SH basis, each texel weighted by its
    // solid angle, then apply the cosine lobe's convolution weights
    // (Ramamoorthi and Hanrahan 2001).
    constexpr double k[9] = {0.282095, 0.488603, 0.488603, 0.488603, 1.092548, 1.092548, 0.315392, 1.092548, 0.546274};
    constexpr double a[9] = {1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25};
    std::array<glm::dvec3, 9> sum{};
    const uint32_t n = cube.size;
    for (int face = 0; face < 6; ++face)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const glm::vec3 raw = cubeDirection(face, (x + 0.5f) / n, (y + 0.5f) / n);
                const double lengthSquared = glm::dot(raw, raw);
                const double solidAngle = 4.0 / (double(n) * n * lengthSquared * std::sqrt(lengthSquared));
                const glm::dvec3 d = glm::dvec3(raw) / std::sqrt(lengthSquared);
                const glm::dvec3 radiance = glm::dvec3(glm::vec3(cube.levels0[face][size_t(y) * n + x])) * solidAngle;
                const double basis[9] = {1.0, d.y, d.z, d.x, d.x * d.y, d.y * d.z, 3.0 * d.z * d.z - 1.0, d.x * d.z,
                                         d.x * d.x - d.y * d.y};
                for (int b = 0; b < 9; ++b) sum[b] += radiance * basis[b];
            }
    std::array<glm::vec3, 9> result;
    for (int b = 0; b < 9; ++b) result[b] = glm::vec3(sum[b] * (a[b] * k[b] * k[b]));
    return result;
}

}  // namespace engine
