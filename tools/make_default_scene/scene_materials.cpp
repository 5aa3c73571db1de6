#include "scene_materials.h"

#include <cstdio>
#include <string>

namespace scenegen {
namespace {

// JSON members here are written each after a comma, so that optional ones
// simply follow one another.

// A textureInfo object: the texture and more members in `extra`.
std::string textureInfo(int index, const std::string& extra = "") {
    return R"({"index":)" + std::to_string(index) + extra + "}";
}

std::string textureTransformScale(double u, double v) {
    return R"(,"extensions":{"KHR_texture_transform":{"scale":[)" + gltf::number(u) + "," + gltf::number(v) + "]}}";
}

// A metallic-roughness material, with more members of pbrMetallicRoughness
// in `pbrExtra` and of the material in `extra`.
std::string pbr(const std::string& name, const glm::vec4& baseColor, double metallic, double roughness,
                const std::string& pbrExtra = "", const std::string& extra = "") {
    return R"({"name":")" + name + R"(","pbrMetallicRoughness":{"baseColorFactor":)" + roundedArray(baseColor) +
           R"(,"metallicFactor":)" + gltf::number(round6(metallic)) + R"(,"roughnessFactor":)" +
           gltf::number(round6(roughness)) + pbrExtra + "}" + extra + "}";
}

}  // namespace

std::string roughnessLabel(double roughness) {
    char text[16];
    std::snprintf(text, sizeof text, "%g", roughness);
    return text;
}

DefaultMaterials addDefaultMaterials(DocumentBuilder& builder, const MaterialTextures& textures) {
    DefaultMaterials out;

    out.floorTiles = builder.addMaterial(pbr(
        "floor_tiles", glm::vec4(1.0f), 0.0, 0.6,
        R"(,"baseColorTexture":)" +
            textureInfo(textures.floorBaseColor, textureTransformScale(kFloorTextureRepeats, kFloorTextureRepeats))));
    {
        const std::string repeat = textureTransformScale(kWallTextureRepeatsU, kWallTextureRepeatsV);
        out.brickWall = builder.addMaterial(
            pbr("brick_wall", glm::vec4(1.0f), 0.0, 0.85,
                R"(,"baseColorTexture":)" + textureInfo(textures.brickBaseColor, repeat),
                R"(,"normalTexture":)" + textureInfo(textures.brickNormal, R"(,"scale":1.0)" + repeat)));
    }
    // Marks the material for a live reflection probe.
    out.mirror = builder.addMaterial(
        pbr("mirror_chrome", glm::vec4(0.95f, 0.95f, 0.95f, 1.0f), 1.0, 0.02, "", R"(,"extras":{"reflective":true})"));
    for (size_t i = 0; i < kRowRoughness.size(); ++i) {
        const std::string label = roughnessLabel(kRowRoughness[i]);
        out.plastic[i] = builder.addMaterial(
            pbr("red_plastic_rough_" + label, glm::vec4(0.72f, 0.06f, 0.04f, 1.0f), 0.0, kRowRoughness[i]));
        // Linear reflectance of gold.
        out.gold[i] = builder.addMaterial(
            pbr("gold_rough_" + label, glm::vec4(1.0f, 0.766f, 0.336f, 1.0f), 1.0, kRowRoughness[i]));
    }
    out.plinth = builder.addMaterial(pbr("plinth_slate", glm::vec4(0.09f, 0.09f, 0.1f, 1.0f), 0.0, 0.7));
    // The factors are 1 so the textures alone decide metal and roughness.
    out.crate =
        builder.addMaterial(pbr("riveted_crate", glm::vec4(1.0f), 1.0, 1.0,
                                R"(,"baseColorTexture":)" + textureInfo(textures.crateBaseColor) +
                                    R"(,"metallicRoughnessTexture":)" + textureInfo(textures.crateMetalRoughness),
                                R"(,"occlusionTexture":)" + textureInfo(textures.crateOcclusion, R"(,"strength":1.0)") +
                                    R"(,"normalTexture":)" + textureInfo(textures.crateNormal, R"(,"scale":1.0)")));
    out.glass = builder.addMaterial(pbr("tinted_glass", glm::vec4(0.55f, 0.8f, 0.95f, 0.4f), 0.0, 0.05, "",
                                        R"(,"alphaMode":"BLEND","doubleSided":true)"));
    out.lattice = builder.addMaterial(pbr("lacquered_lattice", glm::vec4(1.0f), 0.0, 0.45,
                                          R"(,"baseColorTexture":)" + textureInfo(textures.latticeBaseColor),
                                          R"(,"alphaMode":"MASK","alphaCutoff":0.5,"doubleSided":true)"));
    out.ember =
        builder.addMaterial(pbr("ember_glow", glm::vec4(0.06f, 0.03f, 0.02f, 1.0f), 0.0, 0.4, "",
                                R"(,"emissiveFactor":)" + roundedArray(glm::vec3(1.0f, 0.45f, 0.12f)) +
                                    R"(,"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":3.0}})"));
    // White, so that COLOR_0 alone gives each face its colour.
    out.paintedBlock = builder.addMaterial(pbr("vertex_color_paint", glm::vec4(1.0f), 0.0, 0.45));
    out.orbitingBall = builder.addMaterial(pbr("teal_gloss", glm::vec4(0.02f, 0.55f, 0.45f, 1.0f), 0.0, 0.3));
    // Bronze bump-mapped from a height map alone: the renderer derives the
    // normal map (extras.heightTexture, strength in texels of height per unit
    // of the map).
    out.relief = builder.addMaterial(pbr(
        "bronze_relief", glm::vec4(0.62f, 0.43f, 0.26f, 1.0f), 0.6, 0.45, "",
        R"(,"extras":{"heightTexture":{"index":)" + std::to_string(textures.reliefHeight) + R"(,"strength":12.0}})"));

    builder.useExtension("KHR_texture_transform");
    builder.useExtension("KHR_materials_emissive_strength");
    return out;
}

}  // namespace scenegen
