// Which lights can reach a draw (scene/light_reach.h): a light left out must
// give every point of the draw's bounds exactly nothing, as the mesh
// shader's range and cone falloff (shaders/include/lights.glsl) computes it.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/light_reach.h"

namespace {

engine::Bounds box(const glm::vec3& centre, float half) {
    engine::Bounds b;
    b.extend(centre - glm::vec3(half));
    b.extend(centre + glm::vec3(half));
    return b;
}

engine::Scene withLight(engine::Light light, const glm::mat4& world = glm::mat4(1.0f)) {
    engine::Scene scene;
    scene.lights.push_back(light);
    scene.lightInstances.push_back({-1, 0, world});
    return scene;
}

engine::Light point(float range) {
    engine::Light l;
    l.type = engine::Light::Type::Point;
    l.range = range;
    return l;
}

engine::Light spot(float range, float outer) {
    engine::Light l;
    l.type = engine::Light::Type::Spot;
    l.range = range;
    l.innerConeAngle = 0.5f * outer;
    l.outerConeAngle = outer;
    return l;
}

// lights.glsl's incidentRadiance without the colour: the inverse square,
// the range window and the spot's smooth cone (light down its local -Z).
float falloff(const engine::Light& light, const glm::mat4& world, const glm::vec3& p) {
    if (light.type == engine::Light::Type::Directional) return 1.0f;
    const glm::vec3 offset = glm::vec3(world[3]) - p;
    const float d2 = std::max(glm::dot(offset, offset), 1e-8f);
    float attenuation = 1.0f / d2;
    if (light.range > 0.0f) {
        const float ratio = d2 / (light.range * light.range);
        attenuation *= std::clamp(1.0f - ratio * ratio, 0.0f, 1.0f);
    }
    if (light.type == engine::Light::Type::Spot) {
        const glm::vec3 axis = glm::normalize(glm::vec3(world * glm::vec4(0, 0, -1, 0)));
        const float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
        const float scale = 1.0f / std::max(0.001f, cosInner - cosOuter);
        const float cone = std::clamp((glm::dot(axis, -offset / std::sqrt(d2)) - cosOuter) * scale, 0.0f, 1.0f);
        attenuation *= cone * cone;
    }
    return attenuation;
}

TEST(LightReach, DirectionalLightsAndTheKeyLightReachEverything) {
    engine::Light sun;
    EXPECT_EQ(engine::lightsReaching(withLight(sun), box({1e4f, 0, 0}, 1)), 1u);
    EXPECT_EQ(engine::lightsReaching(engine::Scene{}, box({1e4f, 0, 0}, 1)), 1u);  // no lights: the key light
}

TEST(LightReach, APointLightReachesWhatIsWithinItsRange) {
    EXPECT_EQ(engine::lightsReaching(withLight(point(2)), box({3, 3, 3}, 0.5f)), 0u);
    EXPECT_EQ(engine::lightsReaching(withLight(point(2)), box({2.2f, 0, 0}, 0.5f)), 1u);  // its near face at 1.7
    EXPECT_EQ(engine::lightsReaching(withLight(point(0)), box({1e4f, 0, 0}, 1)), 1u);     // range 0: infinite
    // Translated with its node.
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), {10, 0, 0});
    EXPECT_EQ(engine::lightsReaching(withLight(point(2), moved), box({11, 0, 0}, 0.5f)), 1u);
    EXPECT_EQ(engine::lightsReaching(withLight(point(2), moved), box({0, 0, 0}, 0.5f)), 0u);
}

TEST(LightReach, ASpotReachesWhatIsInsideItsOuterCone) {
    const engine::Light cone = spot(0, 0.3f);  // down -Z, 17.2 degrees
    EXPECT_EQ(engine::lightsReaching(withLight(cone), box({0, 0, -5}, 0.1f)), 1u);
    EXPECT_EQ(engine::lightsReaching(withLight(cone), box({1.2f, 0, -5}, 0.1f)), 1u);  // 13.5 degrees off its axis
    EXPECT_EQ(engine::lightsReaching(withLight(cone), box({5, 0, -5}, 0.1f)), 0u);     // 45 degrees
    EXPECT_EQ(engine::lightsReaching(withLight(cone), box({0, 0, 5}, 0.1f)), 0u);      // behind it
    EXPECT_EQ(engine::lightsReaching(withLight(cone), box({0, 0, 0.5f}, 1)), 1u);      // around its apex
}

TEST(LightReach, OnlyTheFirstEightLightsCount) {
    engine::Scene scene = withLight(point(0));
    for (int i = 0; i < 9; ++i) scene.lightInstances.push_back(scene.lightInstances[0]);
    EXPECT_EQ(engine::lightsReaching(scene, box({0, 0, 0}, 1)), 0xffu);
}

// Random lights and boxes: wherever a light is left out, it gives each of
// the box's corners, its centre and many points inside nothing.
TEST(LightReach, ALightLeftOutGivesTheWholeBoxNothing) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const auto inCube = [&] { return glm::vec3(unit(random), unit(random), unit(random)); };  // [0, 1)^3
    int leftOut = 0, kept = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const float range = unit(random) < 0.2f ? 0.0f : 0.5f + 6.0f * unit(random);
        const engine::Light light = unit(random) < 0.5f ? point(range) : spot(range, 0.05f + 1.4f * unit(random));
        const glm::mat4 placed = glm::translate(glm::mat4(1.0f), inCube() * 4.0f - 2.0f);
        const glm::mat4 world = glm::rotate(placed, 6.3f * unit(random), glm::normalize(inCube() + 0.1f));
        const engine::Bounds b = box(inCube() * 12.0f - 6.0f, 0.05f + 1.5f * unit(random));
        if (engine::lightsReaching(withLight(light, world), b) != 0u) {
            ++kept;
            continue;
        }
        ++leftOut;
        for (int i = 0; i < 64; ++i) {
            const glm::vec3 t = i < 8    ? glm::vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1)
                                : i == 8 ? glm::vec3(0.5f)
                                         : inCube();
            const glm::vec3 p = b.min + t * (b.max - b.min);
            ASSERT_EQ(falloff(light, world, p), 0.0f) << "trial " << trial << ", point " << i;
        }
    }
    EXPECT_GT(leftOut, 200);  // the test saw both outcomes often
    EXPECT_GT(kept, 200);
}

}  // namespace
