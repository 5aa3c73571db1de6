#include "scene/light_reach.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

// Whether a box lies wholly outside a light's reach: beyond its range, or
// (its bounding sphere) outside a spot's outer cone. The margin keeps a box
// that touches the range or the cone's edge lit.
bool outOfReach(const Light& light, const glm::mat4& world, const Bounds& box) {
    if (light.type == Light::Type::Directional) return false;
    const glm::vec3 position = glm::vec3(world[3]);
    const glm::vec3 centre = box.center();
    const float radius = 0.5f * glm::length(box.max - box.min);
    const glm::vec3 toCentre = centre - position;
    const float distance = glm::length(toCentre);
    const float margin = 1e-3f * (1.0f + distance + radius);
    const float toBox = glm::length(glm::max(glm::max(box.min - position, position - box.max), glm::vec3(0.0f)));
    if (light.range > 0.0f && toBox > light.range + margin) return true;
    if (light.type != Light::Type::Spot || light.outerConeAngle >= 1.5707f) return false;
    glm::vec3 axis = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    if (glm::length(axis) == 0.0f) return false;
    axis = glm::normalize(axis);
    // In the plane of the axis and the centre: `along` the axis, `across` it.
    const float along = glm::dot(toCentre, axis);
    const float across = std::sqrt(std::max(0.0f, distance * distance - along * along));
    const float c = std::cos(light.outerConeAngle), s = std::sin(light.outerConeAngle);
    // The cone's nearest point is on its side where the centre projects in
    // front of the apex along that side, else the apex itself.
    const float toSide = across * c - along * s;
    const bool nearestOnSide = along * c + across * s >= 0.0f;
    return nearestOnSide ? toSide > radius + margin : distance > radius + margin;
}

}  // namespace

Bounds worldBounds(const Bounds& bounds, const glm::mat4& world) {
    Bounds out;
    if (bounds.empty()) return out;
    for (int i = 0; i < 8; ++i)
        out.extend(
            glm::vec3(world * glm::vec4((i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                                        (i & 4) ? bounds.max.z : bounds.min.z, 1.0f)));
    return out;
}

uint32_t lightsReaching(const Scene& scene, const Bounds& bounds) {
    if (scene.lightInstances.empty()) return 1u;  // the key light, directional
    uint32_t mask = 0;
    const size_t count = std::min<size_t>(scene.lightInstances.size(), kMaxLights);
    for (size_t i = 0; i < count; ++i) {
        const LightInstance& instance = scene.lightInstances[i];
        if (bounds.empty() || !outOfReach(scene.lights[instance.light], instance.world, bounds)) mask |= 1u << i;
    }
    return mask;
}

}  // namespace engine
