#include "reflect/environment/cube_filter.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "base/lobe_sampling.h"

namespace engine {
namespace {

constexpr float kPi = 3.14159265358979f;

std::vector<glm::vec4> halve(const std::vector<glm::vec4>& from, uint32_t size) {
    const uint32_t half = size / 2;
    std::vector<glm::vec4> to(size_t(half) * half);
    for (uint32_t y = 0; y < half; ++y)
        for (uint32_t x = 0; x < half; ++x)
            to[size_t(y) * half + x] =
                0.25f * (from[size_t(2 * y) * size + 2 * x] + from[size_t(2 * y) * size + 2 * x + 1] +
                         from[size_t(2 * y + 1) * size + 2 * x] + from[size_t(2 * y + 1) * size + 2 * x + 1]);
    return to;
}

CubeLevels boxLevels(const CubeFaces& cube) {
    CubeLevels out;
    out.size = cube.size;
    out.levels.push_back(cube.levels0);
    for (uint32_t size = cube.size; size > 1; size /= 2) {
        std::array<std::vector<glm::vec4>, 6> next;
        for (int face = 0; face < 6; ++face) next[face] = halve(out.levels.back()[face], size);
        out.levels.push_back(std::move(next));
    }
    return out;
}

// Trilinear in the box chain.
glm::vec3 sampleLevels(const CubeLevels& box, const glm::vec3& direction, float lod) {
    const float last = float(box.levels.size() - 1);
    lod = std::clamp(lod, 0.0f, last);
    const auto lower = uint32_t(lod);
    const uint32_t upper = std::min(lower + 1, uint32_t(last));
    const float f = lod - float(lower);
    const glm::vec3 a = sampleCubeFaces(box.levels[lower], box.size >> lower, direction);
    if (f == 0.0f || upper == lower) return a;
    return glm::mix(a, sampleCubeFaces(box.levels[upper], box.size >> upper, direction), f);
}

// The GGX-weighted radiance about n for roughness `roughness`.
glm::vec3 prefiltered(const CubeLevels& box, const glm::vec3& n, float roughness) {
    const uint32_t samples = prefilterSamples(roughness);
    const float alpha = roughness * roughness, a2 = alpha * alpha;
    const glm::mat3 basis = basisAround(n);
    const float texelSolidAngle = 4.0f * kPi / (6.0f * float(box.size) * float(box.size));
    glm::vec3 sum(0.0f);
    float weight = 0.0f;
    for (uint32_t i = 0; i < samples; ++i) {
        const float u1 = (float(i) + 0.5f) / float(samples), u2 = radicalInverse(i);
        const float cosTheta = std::sqrt((1.0f - u2) / (1.0f + (a2 - 1.0f) * u2));
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const float phi = 2.0f * kPi * u1;
        const glm::vec3 h = basis * glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
        const glm::vec3 l = 2.0f * cosTheta * h - n;  // v = n
        const float nDotL = glm::dot(n, l);
        if (nDotL <= 0.0f) continue;
        // pdf(l) = D(h) (n.h) / (4 v.h) = D / 4 with v = n.
        const float d = cosTheta * cosTheta * (a2 - 1.0f) + 1.0f;
        const float pdf = a2 / (kPi * d * d) / 4.0f;
        const float sampleSolidAngle = 1.0f / (float(samples) * pdf);
        const float lod = 0.5f * std::log2(sampleSolidAngle / texelSolidAngle);
        sum += sampleLevels(box, l, lod) * nDotL;
        weight += nDotL;
    }
    return weight > 0.0f ? sum / weight : sampleLevels(box, n, 0.0f);
}

CubeLevels ggxLevels(const CubeFaces& cube) {
    const CubeLevels box = boxLevels(cube);
    CubeLevels out;
    out.size = cube.size;
    out.levels.resize(box.levels.size());
    out.levels[0] = cube.levels0;
    for (size_t level = 1; level < box.levels.size(); ++level) {
        const uint32_t size = cube.size >> level;
        const float roughness = mipLevelRoughness(uint32_t(level), cube.size);
        if (roughness <= 0.0f) {
            out.levels[level] = box.levels[level];
            continue;
        }
        for (int face = 0; face < 6; ++face) out.levels[level][face].resize(size_t(size) * size);
        // Rows of all six faces shared between two threads.
        const auto rows = [&](uint32_t first, uint32_t step) {
            for (uint32_t row = first; row < 6 * size; row += step) {
                const int face = int(row / size);
                const uint32_t y = row % size;
                for (uint32_t x = 0; x < size; ++x) {
                    const glm::vec3 n = glm::normalize(
                        cubeDirection(face, (float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size)));
                    out.levels[level][face][size_t(y) * size + x] = glm::vec4(prefiltered(box, n, roughness), 1.0f);
                }
            }
        };
        std::thread other(rows, 1u, 2u);
        rows(0u, 2u);
        other.join();
    }
    return out;
}

}  // namespace

CubeLevels filteredLevels(const CubeFaces& cube, MipFilter filter) {
    return filter == MipFilter::Ggx ? ggxLevels(cube) : boxLevels(cube);
}

float mipLevelRoughness(uint32_t level, uint32_t size) {
    return std::clamp((float(level) - std::log2(float(size)) + 8.0f) / 8.0f, 0.0f, 1.0f);
}

uint32_t prefilterSamples(float roughness) {
    return roughness <= 0.125f ? 4 : roughness <= 0.25f ? 16 : roughness <= 0.5f ? 32 : 64;
}

uint32_t prefilterReach(uint32_t level, uint32_t size) {
    const uint32_t levelSize = std::max(1u, size >> level);
    const float roughness = mipLevelRoughness(level, size);
    // A mirror's level reads its own texel's centre alone.
    if (roughness <= 0.0f) return 1;
    // probe_filter.comp's samples, in double precision.
    const uint32_t samples = prefilterSamples(roughness);
    const double alpha = double(roughness) * roughness, a2 = alpha * alpha;
    const double texelSolidAngle = 4.0 * kPi / (6.0 * double(size) * size);
    const double lastLevel = std::log2(double(size));
    double reach = 0.0;  // in radians
    for (uint32_t i = 0; i < samples; ++i) {
        const double u2 = radicalInverse(i);
        const double cosSquared = (1.0 - u2) / (1.0 + (a2 - 1.0) * u2);
        const double nDotL = 2.0 * cosSquared - 1.0;
        if (nDotL <= 0.0) continue;
        const double d = cosSquared * (a2 - 1.0) + 1.0;
        const double pdf = a2 / (kPi * d * d) / 4.0;
        const double lod = std::clamp(0.5 * std::log2(1.0 / (samples * pdf) / texelSolidAngle), 0.0, lastLevel);
        const double coarsest = std::min(std::floor(lod) + 1.0, lastLevel);  // trilinear reads the level below too
        // Half a texel of that level: 1 / its size in the face plane's [-1, 1] units, at most as many radians.
        const double halfTexel = 1.0 / std::max(1u, size >> uint32_t(coarsest));
        reach = std::max(reach, std::acos(std::min(nDotL, 1.0)) + halfTexel);
    }
    // Plane units (3 reach at most) to texels (levelSize / 2 a unit), and one for the rounding.
    const double texels = std::ceil(1.5 * reach * levelSize) + 1.0;
    return uint32_t(std::min(texels, double(levelSize)));
}

float mipLevelFor(float roughness, uint32_t size) { return roughness * 8.0f + std::log2(float(size)) - 8.0f; }

glm::vec3 sampleCubeFaces(const std::array<std::vector<glm::vec4>, 6>& faces, uint32_t size, const glm::vec3& d) {
    const glm::vec3 a = glm::abs(d);
    if (size == 0 || !(std::max(a.x, std::max(a.y, a.z)) > 0.0f)) return glm::vec3(0.0f);
    const CubeFacePoint point = cubeFacePoint(d);
    const int n = int(size);
    const std::vector<glm::vec4>& texels = faces[size_t(point.face)];
    const glm::vec2 p = glm::vec2(point.s, point.t) * float(n) - 0.5f;
    const glm::vec2 base = glm::floor(p);
    const glm::vec2 f = p - base;
    const auto at = [&](int x, int y) {
        x = std::clamp(x, 0, n - 1);
        y = std::clamp(y, 0, n - 1);
        return glm::vec3(texels[size_t(y) * size_t(n) + size_t(x)]);
    };
    const int x0 = int(base.x), y0 = int(base.y);
    const glm::vec3 top = glm::mix(at(x0, y0), at(x0 + 1, y0), f.x);
    const glm::vec3 bottom = glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), f.x);
    return glm::mix(top, bottom, f.y);
}

}  // namespace engine
