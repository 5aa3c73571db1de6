#pragma once
// A cube map laid out as a labelled cross, for people to look at:
//
//         +Y
//     -X  +Z  +X  -Z
//         -Y
//
// Each face is drawn as stored (s right, t down), so neighbouring edges meet
// and the cross reads as the inside of the cube seen from outside, mirrored.

#include "reflect/environment/environment_map.h"
#include "reflect/image/image_io.h"

namespace engine {

// Radiance is scaled by `exposure`, clamped and sRGB-encoded; the unused
// cells are dark grey, and each face carries its name in a corner.
Pixels cubeCross(const CubeFaces& cube, float exposure = 1.0f);

}  // namespace engine
