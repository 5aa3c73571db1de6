// The static environment's mip levels: the box chain averages, and the GGX
// chain is the GGX-weighted radiance its roughness says, as a brute-force
// integration over many samples finds it, and keeps a uniform environment
// uniform.

#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "reflect/environment/cube_filter.h"

namespace {

constexpr float kPi = 3.14159265358979f;

// Every direction its own colour, d * 0.5 + 0.5, with a bright lobe around +Y.
glm::vec3 radiance(const glm::vec3& d) {
    return d * 0.5f + 0.5f + glm::vec3(4.0f) * std::pow(std::max(d.y, 0.0f), 8.0f);
}

engine::CubeFaces cubeOf(uint32_t size, glm::vec3 (*f)(const glm::vec3&)) {
    engine::CubeFaces cube;
    cube.size = size;
    for (int face = 0; face < 6; ++face)
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x)
                cube.levels0[face].push_back(glm::vec4(
                    f(glm::normalize(engine::cubeDirection(face, (x + 0.5f) / size, (y + 0.5f) / size))), 1.0f));
    return cube;
}

// sum L(l) n.l / sum n.l over GGX samples of the lobe about n (v = n), by
// brute force: many samples, each read from the environment itself.
glm::vec3 bruteForce(const glm::vec3& n, float roughness) {
    const float a2 = roughness * roughness * roughness * roughness;
    const glm::vec3 t = glm::normalize(glm::cross(std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), n));
    const glm::vec3 b = glm::cross(n, t);
    glm::vec3 sum(0.0f);
    float weight = 0.0f;
    const int k = 256;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            const float u1 = (i + 0.5f) / k, u2 = (j + 0.5f) / k;
            const float cosTheta = std::sqrt((1.0f - u2) / (1.0f + (a2 - 1.0f) * u2));
            const float sinTheta = std::sqrt(1.0f - cosTheta * cosTheta);
            const glm::vec3 h =
                t * (sinTheta * std::cos(2 * kPi * u1)) + b * (sinTheta * std::sin(2 * kPi * u1)) + n * cosTheta;
            const glm::vec3 l = 2.0f * cosTheta * h - n;
            const float nDotL = glm::dot(n, l);
            if (nDotL <= 0.0f) continue;
            sum += radiance(glm::normalize(l)) * nDotL;
            weight += nDotL;
        }
    return sum / weight;
}

TEST(CubeFilter, GgxLevelsAreTheGgxWeightedRadianceOfTheirRoughness) {
    const uint32_t size = 64;  // level L stands for roughness (L - 6 + 8) / 8
    const engine::CubeLevels levels = engine::filteredLevels(cubeOf(size, radiance), engine::MipFilter::Ggx);
    ASSERT_EQ(levels.levels.size(), 7u);
    for (uint32_t level : {1u, 2u, 4u}) {
        const float roughness = (float(level) - 6.0f + 8.0f) / 8.0f;
        const uint32_t n = size >> level;
        // Texel centres: what a level stores is what is compared, not its
        // interpolation between texels.
        for (const auto& [face, x, y] :
             {std::tuple{2, 0u, 0u}, std::tuple{0, n / 2, n / 2 - 1}, std::tuple{5, n - 1, 0u}}) {
            const glm::vec3 direction =
                glm::normalize(engine::cubeDirection(face, (x + 0.5f) / float(n), (y + 0.5f) / float(n)));
            const glm::vec3 expected = bruteForce(direction, roughness);
            const glm::vec3 actual(levels.levels[level][size_t(face)][size_t(y) * n + x]);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(actual[c], expected[c], 0.04f * expected[c] + 0.01f)
                    << "level " << level << " (roughness " << roughness << "), face " << face << " texel " << x << ","
                    << y << ", channel " << c;
        }
    }
}

TEST(CubeFilter, AUniformEnvironmentStaysUniformAndBoxLevelsAverage) {
    const engine::CubeLevels ggx = engine::filteredLevels(
        cubeOf(32, [](const glm::vec3&) { return glm::vec3(0.3f, 0.6f, 0.9f); }), engine::MipFilter::Ggx);
    for (const auto& level : ggx.levels)
        for (const auto& face : level)
            for (const glm::vec4& t : face)
                EXPECT_NEAR(glm::length(glm::vec3(t) - glm::vec3(0.3f, 0.6f, 0.9f)), 0.0f, 1e-4f);

    engine::CubeFaces cube = cubeOf(2, [](const glm::vec3&) { return glm::vec3(0.0f); });
    cube.levels0[0] = {glm::vec4(1), glm::vec4(2), glm::vec4(3), glm::vec4(6)};
    const engine::CubeLevels box = engine::filteredLevels(cube, engine::MipFilter::Box);
    ASSERT_EQ(box.levels.size(), 2u);
    EXPECT_EQ(box.levels[1][0][0], glm::vec4(3.0f));
}

}  // namespace
