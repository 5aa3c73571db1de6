#pragma once
// Occlusion and metallic-roughness in one texture (glTF's ORM packing:
// occlusion in R, roughness in G, metallic in B), so that a fragment reads
// both in one texture fetch: on a CPU device each fetch is a sizeable part
// of shading a fragment.

#include "reflect/scene/scene.h"

namespace engine {

// Every material whose occlusion and metallic-roughness textures are read
// alike (the same texture coordinate set, transform, sampler and image size)
// gets occlusionInMetallicRoughness, both references naming one texture:
// where they name different images, a new image holds the occlusion
// image's R with the rest of the metallic-roughness image (made once for each
// pair, whichever materials share it). The images no material names any
// more stay in Scene::images, for uploads to leave out.
void packOcclusion(Scene& scene);

}  // namespace engine
