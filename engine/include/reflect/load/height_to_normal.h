#pragma once
// Bump mapping: a grey-scale height map turned into a glTF tangent-space
// normal map.

#include "reflect/scene/scene.h"

namespace engine {

// What a texel's neighbour is when it lies beyond the last column or row:
// Wrap reads the first column/row (tiling textures stay seamless); Clamp
// reads the texel itself, so the border texels see no slope across the edge.
enum class HeightBorder { Wrap, Clamp };

// The height B(x, y) is the red channel / 255 (a grey image's grey), with x to
// the right (+u) and y the row index, growing down the image (+v, as glTF's
// texture coordinate v does). Forward differences give the slope:
//
//   B_u(x, y) = B(x + 1, y) - B(x, y)   (the right-hand neighbour)
//   B_v(x, y) = B(x, y + 1) - B(x, y)   (the neighbour below)
//
// and the surface normal in the (+u, +v, out of the surface) frame is
// normalize(-s * B_u, -s * B_v, 1), s = `strength` (texels of displacement per
// unit of height difference; 0 gives a flat map, a negative value turns bumps
// into dents).
//
// Sign convention against glTF's. A glTF normal map stores its tangent-space
// normal with +X (red) toward +u, +Y (green) toward the top of the image, i.e.
// toward -v, and +Z (blue) out of the surface. The formula's y axis is +v, down
// the image, the opposite of glTF's green axis, so the green component is
// negated when stored:
//
//   stored = normalize(-s * B_u, +s * B_v, 1), rgb = round((stored * 0.5 + 0.5) * 255), alpha 255.
//
// Check with a bump, one bright texel at (x, y) on black:
//   - the texel above it, (x, y - 1), has the bump as its neighbour below, so
//     B_v = +1 there, and its stored green +s * B_v is positive: green > 128,
//     the normal on the bump's upper side leans toward the top of the image;
//   - the texel left of it, (x - 1, y), has the bump as its right-hand
//     neighbour, so B_u = +1 and red -s * B_u is negative: red < 128, the
//     normal on the bump's left side leans left;
//   - the bump texel itself sees the downward slopes to its right and below
//     (B_u = B_v = -1): red > 128, green < 128, leaning right and down. Forward
//     differences put each slope half a texel right of / below the texel that
//     stores it, which is why the right and lower slopes land on the peak.
// Flat input, and strength 0, give (128, 128, 255).
Image heightToNormalMap(const Image& height, float strength, HeightBorder border);

}  // namespace engine
