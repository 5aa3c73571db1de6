#pragma once
// Simplified triangle lists, for drawing what is small on screen with fewer
// triangles: on a CPU device a triangle covering a pixel costs about what
// one covering sixteen does (fragments are shaded four by four), so a
// detailed mesh seen small costs many times its pixels.

#include "reflect/scene/scene.h"

namespace engine {

// Gives every primitive of at least kFewestTriangles that neither skins nor
// morphs, nor has vertex colours that vary, its levels of detail (Primitive::levelsOfDetail): meshoptimizer's
// simplifier asked for a half, a quarter, ... of its triangles, each level
// kept while it has at most three quarters of the last one's, and at most
// kMostRelativeError of the primitive's extent away from it (the
// simplifier's estimate; the error records twice that, a bound of what its
// triangles stray by between their vertices). Borders stay where they
// are, so that primitives meeting along one do not part. The lists are
// appended to Scene::indices. Primitives that have levels keep them.
void addLevelsOfDetail(Scene& scene);

inline constexpr uint32_t kFewestTriangles = 256;
inline constexpr float kMostRelativeError = 0.05f;

}  // namespace engine
