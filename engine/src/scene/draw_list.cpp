#include "scene/draw_list.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

// A box is invisible when all its corners lie outside one clip plane. The
// planes are linear in homogeneous clip space, so the test holds whatever the
// sign of w.
bool outsideFrustum(const Bounds& bounds, const glm::mat4& clipFromObject) {
    glm::vec4 corners[8];
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p((i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                    (i & 4) ? bounds.max.z : bounds.min.z);
        corners[i] = clipFromObject * glm::vec4(p, 1.0f);
    }
    auto allOutside = [&](auto outside) {
        for (const glm::vec4& c : corners)
            if (!outside(c)) return false;
        return true;
    };
    return allOutside([](const glm::vec4& c) { return c.x < -c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.x > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y < -c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.z > c.w; }) ||  // nearer than the near plane
           allOutside([](const glm::vec4& c) { return c.z < 0.0f; });   // beyond the far plane
}

// Keeps the first primitive of each material, rigid and deformed apart, and
// those of `apart` apart (their draws may go through pipelines of their own).
void keepOnePerMaterial(const Scene& scene, const std::vector<int>& apart, std::vector<DrawItem>& items) {
    std::vector<DrawItem> kept;
    const auto deformed = [&](const DrawItem& item) { return scene.meshInstances[item.instance].deformed(); };
    const auto keptApart = [&](const DrawItem& item) {
        return std::find(apart.begin(), apart.end(), int(item.instance)) != apart.end();
    };
    for (const DrawItem& item : items)
        if (std::none_of(kept.begin(), kept.end(), [&](const DrawItem& k) {
                return k.primitive->material == item.primitive->material && deformed(k) == deformed(item) &&
                       keptApart(k) == keptApart(item);
            }))
            kept.push_back(item);
    items = std::move(kept);
}

// The coarsest of the primitive's levels of detail that strays at most
// limit.pixels (the instance's largest scale, conservatively), else its full
// list. Through a perspective projection a length across the view covers
// pixelsPerUnit / (depth * cos(angle off the axis)) pixels, no more than
// pixelsPerUnit / (distance * cos^2(angle)): taken from the bounds' nearest
// point, at the widest angle any of them can be seen at (their centre's
// plus their angular radius, at most the view's corners').
void chooseDetail(const Scene& scene, const Primitive& primitive, const Bounds& bounds, const glm::mat4& viewFromObject,
                  const DetailLimit& limit, DrawItem& item) {
    if (!(limit.pixels > 0.0f) || primitive.levelsOfDetail.empty()) return;
    const glm::mat3 linear(viewFromObject);
    const float scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
    float pixelsPerUnit = limit.pixelsPerUnit * scale;
    if (limit.perspective) {
        const glm::vec3 centre = glm::vec3(viewFromObject * glm::vec4(bounds.center(), 1.0f));
        const float distance = glm::length(centre);
        const float radius = 0.5f * glm::length(bounds.max - bounds.min) * scale;
        const float nearest = distance - radius;
        if (!(nearest > 0.0f)) return;  // the eye is within the bounds
        const float centreAngle = std::acos(std::clamp(-centre.z / distance, -1.0f, 1.0f));
        const float radiusAngle = std::asin(std::min(radius / distance, 1.0f));
        const float cosine = std::max(std::cos(centreAngle + radiusAngle), limit.cornerCosine);
        pixelsPerUnit /= nearest * cosine * cosine;
    }
    for (const LevelOfDetail& level : primitive.levelsOfDetail) {
        if (!(level.error * pixelsPerUnit <= limit.pixels)) break;
        if (size_t(level.firstIndex) + level.indexCount > scene.indices.size()) break;
        item.firstIndex = level.firstIndex;
        item.indexCount = level.indexCount;
    }
}

}  // namespace

DetailLimit detailLimit(float pixels, const glm::mat4& projection, uint32_t height) {
    // A perspective projection's w is the depth (its third column's w is
    // -1); an orthographic one's is 1. Its corners lie 1 / [0][0] and
    // 1 / [1][1] across per unit of depth.
    const float tangentX = 1.0f / projection[0][0], tangentY = 1.0f / projection[1][1];
    const float cornerCosine = 1.0f / std::sqrt(1.0f + tangentX * tangentX + tangentY * tangentY);
    return {pixels, std::abs(projection[1][1]) * 0.5f * float(height), projection[2][3] != 0.0f, cornerCosine};
}

DrawList buildDrawList(const Scene& scene, const glm::mat4& viewProjection, const glm::mat4& view,
                       const DrawPolicy& policy) {
    DrawList list;
    for (size_t i = 0; i < scene.meshInstances.size(); ++i) {
        if (int(i) == policy.excludedInstance) continue;
        const MeshInstance& instance = scene.meshInstances[i];
        const glm::mat4 clipFromObject = viewProjection * instance.world;
        const Mesh& mesh = scene.meshes[instance.mesh];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const Primitive& primitive = mesh.primitives[p];
            const Bounds& bounds = instance.bounds(mesh, p);
            if (primitive.indexCount == 0 || bounds.empty()) continue;
            if (policy.cull && outsideFrustum(bounds, clipFromObject)) continue;
            const Material& material =
                primitive.material >= 0 ? scene.materials[primitive.material] : scene.defaultMaterial;
            glm::vec3 center = glm::vec3(view * instance.world * glm::vec4(bounds.center(), 1.0f));
            DrawItem item{&primitive, uint32_t(i), -center.z, primitive.firstIndex, primitive.indexCount};
            if (!instance.deformed())
                chooseDetail(scene, primitive, bounds, view * instance.world, policy.detail, item);
            (material.alphaMode == AlphaMode::Blend  ? list.blend
             : material.alphaMode == AlphaMode::Mask ? list.mask
                                                     : list.opaque)
                .push_back(item);
        }
    }
    if (policy.onePerMaterial) {
        keepOnePerMaterial(scene, policy.keptApart, list.opaque);
        keepOnePerMaterial(scene, policy.keptApart, list.mask);
        keepOnePerMaterial(scene, policy.keptApart, list.blend);
    }
    const auto nearer = [](const DrawItem& a, const DrawItem& b) { return a.depth < b.depth; };
    std::stable_sort(list.opaque.begin(), list.opaque.end(), nearer);
    std::stable_sort(list.mask.begin(), list.mask.end(), nearer);
    std::stable_sort(list.blend.begin(), list.blend.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.depth > b.depth; });
    return list;
}

}  // namespace engine
