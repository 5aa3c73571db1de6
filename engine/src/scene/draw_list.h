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
    // What to draw of Scene::indices: the primitive's list or one of its levels of detail.
    uint32_t firstIndex;
    uint32_t indexCount;
};

struct DrawList {
    std::vector<DrawItem> opaque;  // nearest first
    std::vector<DrawItem> mask;    // alpha-masked, nearest first
    std::vector<DrawItem> blend;   // farthest first
};

// How far on screen a level of detail may stray from its primitive's full
// triangle list for a draw list to use it.
struct DetailLimit {
    float pixels = 0.0f;  // 0: always the full list
    // Pixels across one unit of length one unit in front of the eye (for an
    // orthographic view, anywhere).
    float pixelsPerUnit = 0.0f;
    bool perspective = true;
    // The cosine of the widest angle off the view's axis it shows (its
    // corners'), where a length covers the most pixels.
    float cornerCosine = 1.0f;
};
// `pixels` of a view through `projection` whose viewport is `height` pixels high.
DetailLimit detailLimit(float pixels, const glm::mat4& projection, uint32_t height);

struct DrawPolicy {
    bool cull = true;             // leave out primitives outside the frustum
    bool onePerMaterial = false;  // only the first rigid and deformed primitive of each material (pipeline warm-up)
    int excludedInstance = -1;    // a probe's owner, which its own capture must not show
    // With onePerMaterial, these instances' primitives are kept apart from
    // the rest: probe owners, which draw through pipelines of their own.
    std::vector<int> keptApart;
    DetailLimit detail;
};

DrawList buildDrawList(const Scene& scene, const glm::mat4& viewProjection, const glm::mat4& view,
                       const DrawPolicy& policy);

}  // namespace engine
