#pragma once
// The project's default scene: a small tiled room with a row of plastic and
// a row of gold spheres of increasing roughness, a mirror sphere in the
// middle, a textured crate, tinted glass, a cut-out lattice, a glowing ring, a
// vertex-coloured block, a relief plaque bump-mapped from a height map and
// lit at a grazing angle, four punctual lights and a 16:9 camera.

#include <vector>

#include "document_builder.h"
#include "procedural_textures.h"

namespace scenegen {

struct DefaultSceneImages {
    TextureImage floorBaseColor;
    BrickTextures brick;
    CrateTextures crate;
    TextureImage latticeBaseColor;
    TextureImage reliefHeight;

    std::vector<const TextureImage*> all() const;
};

DefaultSceneImages makeDefaultSceneImages();

// Adds everything to `builder`; the images are referenced by file name.
void buildDefaultScene(DocumentBuilder& builder, const DefaultSceneImages& images);

}  // namespace scenegen
