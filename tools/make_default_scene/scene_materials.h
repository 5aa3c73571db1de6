#pragma once
// The default scene's materials.

#include <array>
#include <string>

#include "document_builder.h"

namespace scenegen {

// Roughness steps of the two sphere rows, left to right.
inline constexpr std::array<double, 5> kRowRoughness = {0.05, 0.25, 0.5, 0.75, 1.0};

// Texture indices the materials refer to.
struct MaterialTextures {
    int floorBaseColor = -1;
    int brickBaseColor = -1;
    int brickNormal = -1;
    int crateBaseColor = -1;
    int crateMetalRoughness = -1;
    int crateOcclusion = -1;
    int crateNormal = -1;
    int latticeBaseColor = -1;
    int reliefHeight = -1;
};

// Material indices.
struct DefaultMaterials {
    int floorTiles = -1;
    int brickWall = -1;
    int mirror = -1;
    std::array<int, kRowRoughness.size()> plastic{};
    std::array<int, kRowRoughness.size()> gold{};
    int plinth = -1;
    int crate = -1;
    int glass = -1;
    int lattice = -1;
    int ember = -1;
    int paintedBlock = -1;
    int orbitingBall = -1;
    int relief = -1;
};

// Floor tiles repeat this many times across the 12 m floor (0.75 m tiles,
// two per texture); bricks once per metre of the 12 x 4 m walls.
inline constexpr double kFloorTextureRepeats = 8.0;
inline constexpr double kWallTextureRepeatsU = 12.0;
inline constexpr double kWallTextureRepeatsV = 4.0;

DefaultMaterials addDefaultMaterials(DocumentBuilder& builder, const MaterialTextures& textures);

// "0.05" for 0.05, "1" for 1.0: roughness as it appears in names.
std::string roughnessLabel(double roughness);

}  // namespace scenegen
