#pragma once
// The walker scene: a skinned character of eleven joints walking a circle
// around a chrome ball on a floor, with a directional light and a camera. Two
// animations: "walk cycle" (one second: legs, knees, arms, hips) and "circle"
// (eight seconds once round), which loop on their own and play together.

#include "gltf_writer.h"

namespace walker {

// The whole document, its binary buffer in builder.bin. `detail` multiplies
// the character's segments and rings (the committed scene's is 1).
gltf::GltfBuilder buildWalkerScene(int detail = 1);

}  // namespace walker
