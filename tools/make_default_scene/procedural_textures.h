#pragma once
// The default scene's procedural textures. Each function returns finished
// images named with the file names the glTF file refers to.

#include "texture_image.h"

namespace scenegen {

// sRGB base colour of the floor: a 2 x 2 checker of stone tiles with grout,
// meant to repeat.
TextureImage makeFloorBaseColor(int size);

// One square metre of running-bond brickwork (2 x 4 bricks of 0.5 x 0.25 m),
// meant to repeat.
struct BrickTextures {
    TextureImage baseColor;  // sRGB
    TextureImage normal;     // linear, tangent space
};
BrickTextures makeBrickTextures(int size);

// One face of a steel-framed crate with riveted frame and painted planks.
struct CrateTextures {
    TextureImage baseColor;        // sRGB
    TextureImage metalRoughness;   // linear: G = roughness, B = metallic
    TextureImage occlusion;        // linear: R (copied to G and B)
    TextureImage normal;           // linear, tangent space
};
CrateTextures makeCrateTextures(int size);

// sRGB base colour with a cut-out lattice of interlocking rings in alpha.
TextureImage makeLatticeBaseColor(int size);

// Width : height of the relief plaque that makeReliefHeight is drawn for.
inline constexpr float kReliefAspect = 3.0f;

// A grey-scale height map (linear, 0 low, 1 high) of a relief plaque: a
// raised frame and five bosses ringed with studs, on hammered metal. The
// material uses it as extras.heightTexture: the renderer derives the normals.
TextureImage makeReliefHeight(int size);

}  // namespace scenegen
