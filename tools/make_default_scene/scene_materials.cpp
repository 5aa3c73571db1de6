#include "scene_materials.h"

#include <cstdio>
#include <string>
#include <utility>

namespace scenegen {
namespace {

tinygltf::Value textureTransformScale(double u, double v) {
    tinygltf::Value::Object transform;
    transform["scale"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(u), tinygltf::Value(v)});
    return tinygltf::Value(std::move(transform));
}

tinygltf::Material pbr(const std::string& name, const glm::vec4& baseColor, double metallic, double roughness) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = rounded(baseColor);
    m.pbrMetallicRoughness.metallicFactor = round6(metallic);
    m.pbrMetallicRoughness.roughnessFactor = round6(roughness);
    return m;
}

}  // namespace

std::string roughnessLabel(double roughness) {
    char text[16];
    std::snprintf(text, sizeof text, "%g", roughness);
    return text;
}

DefaultMaterials addDefaultMaterials(GltfBuilder& builder, const MaterialTextures& textures) {
    DefaultMaterials out;

    {
        tinygltf::Material m = pbr("floor_tiles", glm::vec4(1.0f), 0.0, 0.6);
        m.pbrMetallicRoughness.baseColorTexture.index = textures.floorBaseColor;
        m.pbrMetallicRoughness.baseColorTexture.extensions["KHR_texture_transform"] =
            textureTransformScale(kFloorTextureRepeats, kFloorTextureRepeats);
        out.floorTiles = builder.addMaterial(std::move(m));
    }
    {
        tinygltf::Material m = pbr("brick_wall", glm::vec4(1.0f), 0.0, 0.85);
        m.pbrMetallicRoughness.baseColorTexture.index = textures.brickBaseColor;
        m.pbrMetallicRoughness.baseColorTexture.extensions["KHR_texture_transform"] =
            textureTransformScale(kWallTextureRepeatsU, kWallTextureRepeatsV);
        m.normalTexture.index = textures.brickNormal;
        m.normalTexture.scale = 1.0;
        m.normalTexture.extensions["KHR_texture_transform"] =
            textureTransformScale(kWallTextureRepeatsU, kWallTextureRepeatsV);
        out.brickWall = builder.addMaterial(std::move(m));
    }
    {
        tinygltf::Material m = pbr("mirror_chrome", glm::vec4(0.95f, 0.95f, 0.95f, 1.0f), 1.0, 0.02);
        // Marks the material for a live reflection probe.
        tinygltf::Value::Object extras;
        extras["reflective"] = tinygltf::Value(true);
        m.extras = tinygltf::Value(std::move(extras));
        out.mirror = builder.addMaterial(std::move(m));
    }
    for (size_t i = 0; i < kRowRoughness.size(); ++i) {
        const std::string label = roughnessLabel(kRowRoughness[i]);
        out.plastic[i] = builder.addMaterial(
            pbr("red_plastic_rough_" + label, glm::vec4(0.72f, 0.06f, 0.04f, 1.0f), 0.0, kRowRoughness[i]));
        // Linear reflectance of gold.
        out.gold[i] = builder.addMaterial(
            pbr("gold_rough_" + label, glm::vec4(1.0f, 0.766f, 0.336f, 1.0f), 1.0, kRowRoughness[i]));
    }
    out.plinth = builder.addMaterial(pbr("plinth_slate", glm::vec4(0.09f, 0.09f, 0.1f, 1.0f), 0.0, 0.7));
    {
        // The factors are 1 so the textures alone decide metal and roughness.
        tinygltf::Material m = pbr("riveted_crate", glm::vec4(1.0f), 1.0, 1.0);
        m.pbrMetallicRoughness.baseColorTexture.index = textures.crateBaseColor;
        m.pbrMetallicRoughness.metallicRoughnessTexture.index = textures.crateMetalRoughness;
        m.occlusionTexture.index = textures.crateOcclusion;
        m.occlusionTexture.strength = 1.0;
        m.normalTexture.index = textures.crateNormal;
        m.normalTexture.scale = 1.0;
        out.crate = builder.addMaterial(std::move(m));
    }
    {
        tinygltf::Material m = pbr("tinted_glass", glm::vec4(0.55f, 0.8f, 0.95f, 0.4f), 0.0, 0.05);
        m.alphaMode = "BLEND";
        m.doubleSided = true;
        out.glass = builder.addMaterial(std::move(m));
    }
    {
        tinygltf::Material m = pbr("lacquered_lattice", glm::vec4(1.0f), 0.0, 0.45);
        m.pbrMetallicRoughness.baseColorTexture.index = textures.latticeBaseColor;
        m.alphaMode = "MASK";
        m.alphaCutoff = 0.5;
        m.doubleSided = true;
        out.lattice = builder.addMaterial(std::move(m));
    }
    {
        tinygltf::Material m = pbr("ember_glow", glm::vec4(0.06f, 0.03f, 0.02f, 1.0f), 0.0, 0.4);
        m.emissiveFactor = rounded(glm::vec3(1.0f, 0.45f, 0.12f));
        tinygltf::Value::Object strength;
        strength["emissiveStrength"] = tinygltf::Value(3.0);
        m.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(std::move(strength));
        out.ember = builder.addMaterial(std::move(m));
    }
    // White, so that COLOR_0 alone gives each face its colour.
    out.paintedBlock = builder.addMaterial(pbr("vertex_color_paint", glm::vec4(1.0f), 0.0, 0.45));
    out.orbitingBall = builder.addMaterial(pbr("teal_gloss", glm::vec4(0.02f, 0.55f, 0.45f, 1.0f), 0.0, 0.3));

    {
        // Bronze bump-mapped from a height map alone: the renderer derives
        // the normal map (extras.heightTexture, strength in texels of height
        // per unit of the map).
        tinygltf::Material m = pbr("bronze_relief", glm::vec4(0.62f, 0.43f, 0.26f, 1.0f), 0.6, 0.45);
        tinygltf::Value::Object height;
        height["index"] = tinygltf::Value(textures.reliefHeight);
        height["strength"] = tinygltf::Value(12.0);
        tinygltf::Value::Object extras;
        extras["heightTexture"] = tinygltf::Value(std::move(height));
        m.extras = tinygltf::Value(std::move(extras));
        out.relief = builder.addMaterial(std::move(m));
    }

    builder.useExtension("KHR_texture_transform");
    builder.useExtension("KHR_materials_emissive_strength");
    return out;
}

}  // namespace scenegen
