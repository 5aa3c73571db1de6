#include "reflect/scene/probe_box.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "reflect/environment/environment_map.h"

namespace engine {
namespace {

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;  // not normalised: distances are in its units
};

// The nearest t > 0 at which `ray` meets triangle (a, b, c), from either
// side; INFINITY where it misses (Moller and Trumbore).
float hitTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 e1 = b - a, e2 = c - a;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (std::fabs(det) < 1e-20f) return INFINITY;
    const float inverse = 1.0f / det;
    const glm::vec3 s = ray.origin - a;
    const float u = glm::dot(s, p) * inverse;
    if (u < 0.0f || u > 1.0f) return INFINITY;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) * inverse;
    if (v < 0.0f || u + v > 1.0f) return INFINITY;
    const float t = glm::dot(e2, q) * inverse;
    return t > 0.0f ? t : INFINITY;
}

// Whether `ray` meets `box` before `limit`.
bool hitsBox(const Ray& ray, const Bounds& box, float limit) {
    float near = 0.0f, far = limit;
    for (int axis = 0; axis < 3; ++axis) {
        const float inverse = 1.0f / ray.direction[axis];
        float t0 = (box.min[axis] - ray.origin[axis]) * inverse;
        float t1 = (box.max[axis] - ray.origin[axis]) * inverse;
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far) return false;
    }
    return true;
}

// The nearest hit of `ray` (world space) on the scene's rigid instances but `owner`.
float nearestHit(const Scene& scene, int owner, const Ray& ray) {
    float nearest = INFINITY;
    for (size_t i = 0; i < scene.meshInstances.size(); ++i) {
        const MeshInstance& instance = scene.meshInstances[i];
        if (int(i) == owner || instance.deformed()) continue;
        // In the instance's own space the same t reaches the same point.
        const glm::mat4 toLocal = glm::inverse(instance.world);
        const Ray local{glm::vec3(toLocal * glm::vec4(ray.origin, 1.0f)),
                        glm::vec3(toLocal * glm::vec4(ray.direction, 0.0f))};
        for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
            if (!hitsBox(local, primitive.bounds, nearest)) continue;
            // A primitive whose indices the scene does not hold (one made in
            // code) has no triangles.
            if (size_t(primitive.firstIndex) + primitive.indexCount > scene.indices.size()) continue;
            for (uint32_t k = 0; k + 2 < primitive.indexCount; k += 3) {
                const uint32_t* index = &scene.indices[primitive.firstIndex + k];
                if (std::max({index[0], index[1], index[2]}) >= scene.vertices.size()) continue;
                nearest = std::min(
                    nearest, hitTriangle(local, scene.vertices[index[0]].position, scene.vertices[index[1]].position,
                                         scene.vertices[index[2]].position));
            }
        }
    }
    return nearest;
}

}  // namespace

std::optional<Bounds> fitProbeBox(const Scene& scene, int owner, const glm::vec3& centre) {
    constexpr int kRaysPerSide = 5;  // per face, along each of its axes
    Bounds box{glm::vec3(-kOpenProbeBoxSide), glm::vec3(kOpenProbeBoxSide)};
    bool anyWall = false;
    for (int face = 0; face < 6; ++face) {
        const int axis = face / 2;
        const float sign = face % 2 == 0 ? 1.0f : -1.0f;
        std::vector<float> hits;
        for (int j = 0; j < kRaysPerSide; ++j)
            for (int i = 0; i < kRaysPerSide; ++i) {
                // Over the face's middle 80%, with the axis component 1, so
                // that t is the distance along the axis.
                const float s = 0.1f + 0.8f * (float(i) + 0.5f) / kRaysPerSide;
                const float t = 0.1f + 0.8f * (float(j) + 0.5f) / kRaysPerSide;
                glm::vec3 direction = cubeDirection(face, s, t);
                direction /= std::fabs(direction[axis]);
                const float hit = nearestHit(scene, owner, {centre, direction});
                if (std::isfinite(hit)) hits.push_back(hit);
            }
        if (2 * hits.size() <= size_t(kRaysPerSide * kRaysPerSide)) continue;
        // In a convex room every hit on a floor, ceiling or side wall, and on
        // anything standing in the room, is nearer along the axis than the
        // wall itself: the wall is the farthest hit.
        const float wall = *std::max_element(hits.begin(), hits.end());
        anyWall = true;
        (sign > 0.0f ? box.max : box.min)[axis] = centre[axis] + sign * wall;
    }
    if (!anyWall) return std::nullopt;
    return box;
}

}  // namespace engine
