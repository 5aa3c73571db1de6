#pragma once
// What one pass of the scene draws, chosen on the CPU: the primitives whose
// bounds meet the view's frustum, opaque and masked ones front to back (so
// that depth testing before shading rejects what is hidden), blended ones
// back to front.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reflect/scene/scene.h"

namespace engine {

struct DrawItem {
    const Primitive* primitive;
    uint32_t instance;  // into Scene::meshInstances
    float depth;        // view-space distance of the bounds' centre, for sorting
};

struct DrawList {
    std::vector<DrawItem> opaque;  // nearest first
    std::vector<DrawItem> mask;    // alpha-masked, nearest first
    std::vector<DrawItem> blend;   // farthest first
};

struct DrawPolicy {
    bool cull = true;             // leave out primitives outside the frustum
    bool onePerMaterial = false;  // only the first rigid and deformed primitive of each material (pipeline warm-up)
    int excludedInstance = -1;    // a probe's owner, which its own capture must not show
    // With onePerMaterial, these instances' primitives are kept apart from
    // the rest: probe owners, which draw through pipelines of their own.
    std::vector<int> keptApart;
};

DrawList buildDrawList(const Scene& scene, const glm::mat4& viewProjection, const glm::mat4& view,
                       const DrawPolicy& policy);

}  // namespace engine
