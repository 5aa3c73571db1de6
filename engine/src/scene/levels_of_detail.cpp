#include "reflect/scene/levels_of_detail.h"

#include <limits>
#include <vector>

#include <meshoptimizer.h>

namespace engine {
namespace {

constexpr uint32_t kFewestTrianglesKept = 32;  // no level smaller than this: its draw would cost more than it saves
// The simplifier's error is how far its vertices lie from the planes of the
// triangles they replace; a level's triangles, spanning a curved surface,
// stray up to 1.6 times as far between their vertices (a UV sphere's edge
// midpoints). Twice the estimate covers that.
constexpr float kErrorMargin = 2.0f;

void simplify(Scene& scene, Primitive& primitive) {
    std::vector<uint32_t> local(primitive.indexCount);
    for (uint32_t i = 0; i < primitive.indexCount; ++i) {
        local[i] = scene.indices[primitive.firstIndex + i] - primitive.firstVertex;
        if (local[i] >= primitive.vertexCount) return;  // not a list over its own vertices
    }
    // The simplifier weighs positions alone: where vertex colours vary, a
    // level that keeps the surface would still smear them.
    const Vertex* vertices = &scene.vertices[primitive.firstVertex];
    for (uint32_t v = 1; v < primitive.vertexCount; ++v)
        if (vertices[v].color != vertices[0].color) return;
    const float* positions = &vertices[0].position.x;
    const float extent = meshopt_simplifyScale(positions, primitive.vertexCount, sizeof(Vertex));
    std::vector<uint32_t> simplified(local.size());
    size_t previous = local.size();
    for (size_t target = local.size() / 6 * 3; target / 3 >= kFewestTrianglesKept; target = target / 6 * 3) {
        float error = 0.0f;
        const size_t count =
            meshopt_simplify(simplified.data(), local.data(), local.size(), positions, primitive.vertexCount,
                             sizeof(Vertex), target, kMostRelativeError, meshopt_SimplifyLockBorder, &error);
        if (count == 0 || count > previous / 4 * 3) return;
        if (scene.indices.size() + count > std::numeric_limits<uint32_t>::max()) return;
        primitive.levelsOfDetail.push_back(
            {uint32_t(scene.indices.size()), uint32_t(count), kErrorMargin * error * extent});
        for (size_t i = 0; i < count; ++i) scene.indices.push_back(simplified[i] + primitive.firstVertex);
        previous = count;
    }
}

}  // namespace

void addLevelsOfDetail(Scene& scene) {
    for (Mesh& mesh : scene.meshes)
        for (Primitive& primitive : mesh.primitives) {
            const bool valid = size_t(primitive.firstIndex) + primitive.indexCount <= scene.indices.size() &&
                               size_t(primitive.firstVertex) + primitive.vertexCount <= scene.vertices.size();
            if (!valid || primitive.indexCount % 3 != 0 || !primitive.levelsOfDetail.empty() ||
                primitive.indexCount / 3 < kFewestTriangles || primitive.skinnable() || primitive.morphTargets > 0)
                continue;
            simplify(scene, primitive);
        }
}

}  // namespace engine
