// Materials, texture references with KHR_texture_transform, samplers.

#include <limits>

#include <glm/gtc/constants.hpp>

#include "loader_test_support.h"
#include "reflect/scene/variants.h"

using namespace loader_test;

namespace {

std::string pngImage() {
    return R"({"uri":")" + dataUri(encodePng(1, 1, 4, {255, 255, 255, 255}), "image/png") + "\"}";
}

// One image, one texture (with `textureExtra` members), and `materials`.
GltfBuilder withMaterials(const std::vector<std::string>& materials, const std::string& textureExtra = "") {
    GltfBuilder g;
    g.images.push_back(pngImage());
    g.textures.push_back(R"({"source":0)" + (textureExtra.empty() ? "" : "," + textureExtra) + "}");
    g.materials = materials;
    return g;
}

glm::vec2 transformUv(const engine::TextureRef& ref, glm::vec2 uv) {
    return glm::vec2(ref.transform * glm::vec3(uv, 1));
}

void expectNear(glm::vec2 actual, glm::vec2 expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-6f);
    EXPECT_NEAR(actual.y, expected.y, 1e-6f);
}

}  // namespace

TEST(Materials, EveryFactorAndTexture) {
    TempDir dir;
    GltfBuilder g = withMaterials({R"({
        "name": "painted",
        "pbrMetallicRoughness": {
            "baseColorFactor": [0.5, 0.25, 0.125, 0.75],
            "baseColorTexture": {"index": 0, "texCoord": 1},
            "metallicFactor": 0.3,
            "roughnessFactor": 0.6,
            "metallicRoughnessTexture": {"index": 0}
        },
        "normalTexture": {"index": 0, "scale": 0.8},
        "occlusionTexture": {"index": 0, "strength": 0.4},
        "emissiveTexture": {"index": 0},
        "emissiveFactor": [1, 0.5, 0.25],
        "alphaMode": "MASK",
        "alphaCutoff": 0.3,
        "doubleSided": true
    })"});
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.materials.size(), 1u);
    const engine::Material& m = scene.materials[0];
    EXPECT_EQ(m.name, "painted");
    EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 0.125f, 0.75f));
    EXPECT_EQ(m.baseColorTexture.texture, 0);
    EXPECT_EQ(m.baseColorTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(m.metallicFactor, 0.3f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 0.6f);
    EXPECT_TRUE(m.metallicRoughnessTexture.present());
    EXPECT_TRUE(m.normalTexture.present());
    EXPECT_FLOAT_EQ(m.normalScale, 0.8f);
    EXPECT_TRUE(m.occlusionTexture.present());
    EXPECT_FLOAT_EQ(m.occlusionStrength, 0.4f);
    EXPECT_TRUE(m.emissiveTexture.present());
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(m.emissiveStrength, 1.0f);
    EXPECT_EQ(m.alphaMode, engine::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
    EXPECT_TRUE(m.doubleSided);
    EXPECT_EQ(m.baseColorTexture.transform, glm::mat3(1.0f));
}

TEST(Materials, DefaultsOfAnEmptyMaterial) {
    TempDir dir;
    GltfBuilder g;
    g.materials = {"{}", R"({"alphaMode":"BLEND"})"};
    const engine::Scene scene = loadText(dir, g.json());
    const engine::Material& m = scene.materials[0];
    EXPECT_EQ(m.baseColorFactor, glm::vec4(1));
    EXPECT_FLOAT_EQ(m.metallicFactor, 1.0f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 1.0f);
    EXPECT_FALSE(m.baseColorTexture.present());
    EXPECT_EQ(m.emissiveFactor, glm::vec3(0));
    EXPECT_EQ(m.alphaMode, engine::AlphaMode::Opaque);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f);
    EXPECT_FALSE(m.doubleSided);
    EXPECT_EQ(scene.materials[1].alphaMode, engine::AlphaMode::Blend);
}

TEST(Materials, PrimitiveMaterialIndex) {
    TempDir dir;
    GltfBuilder g;
    g.materials = {"{}", "{}"};
    g.addPositions(kTriangle);
    g.meshes.push_back(R"({"primitives":[{"attributes":{"POSITION":0},"material":1},{"attributes":{"POSITION":0}}]})");
    const engine::Scene scene = loadText(dir, g.json());
    EXPECT_EQ(scene.meshes[0].primitives[0].material, 1);
    EXPECT_EQ(scene.meshes[0].primitives[1].material, -1);
}

TEST(Materials, EmissiveStrength) {
    TempDir dir;
    GltfBuilder g;
    g.materials = {
        R"({"emissiveFactor":[1,1,1],"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":6.5}}})"};
    g.extraMembers = R"("extensionsUsed":["KHR_materials_emissive_strength"])";
    const engine::Scene scene = loadText(dir, g.json());
    EXPECT_FLOAT_EQ(scene.materials[0].emissiveStrength, 6.5f);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(Materials, TextureTransformFollowsTheSpecExample) {
    TempDir dir;
    // KHR_texture_transform's example: the lower left quadrant of the image,
    // rotated clockwise by 90 degrees.
    GltfBuilder g = withMaterials({R"({"emissiveTexture":{"index":0,"extensions":{"KHR_texture_transform":
                                      {"offset":[0,1],"rotation":1.57079632679,"scale":[0.5,0.5]}}}})"});
    const engine::Scene scene = loadText(dir, g.json());
    const engine::TextureRef& ref = scene.materials[0].emissiveTexture;
    expectNear(transformUv(ref, {0, 0}), {0, 1});
    expectNear(transformUv(ref, {1, 0}), {0, 0.5f});
    expectNear(transformUv(ref, {0, 1}), {0.5f, 1});
    expectNear(transformUv(ref, {1, 1}), {0.5f, 0.5f});
}

TEST(Materials, TextureTransformOrderIsTranslateRotateScale) {
    TempDir dir;
    GltfBuilder g = withMaterials({R"({"normalTexture":{"index":0,"texCoord":0,"extensions":{"KHR_texture_transform":
                                      {"offset":[0.25,0.5],"rotation":0.5,"scale":[2,3],"texCoord":1}}}})"});
    const engine::Scene scene = loadText(dir, g.json());
    const engine::TextureRef& ref = scene.materials[0].normalTexture;
    EXPECT_EQ(ref.texCoord, 1);  // the extension overrides the textureInfo
    // uv (1, 1): scaled (2, 3); rotated u' = cos 2 + sin 3, v' = -sin 2 + cos 3; then offset.
    const float c = std::cos(0.5f), s = std::sin(0.5f);
    expectNear(transformUv(ref, {1, 1}), {0.25f + 2 * c + 3 * s, 0.5f - 2 * s + 3 * c});
}

TEST(Materials, UnsupportedTexCoordFallsBackWithAWarning) {
    TempDir dir;
    GltfBuilder g = withMaterials({R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"texCoord":2}}})"});
    const engine::Scene scene = loadText(dir, g.json());
    EXPECT_EQ(scene.materials[0].baseColorTexture.texCoord, 0);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("uses TEXCOORD_2"), std::string::npos) << scene.warnings[0];
}

TEST(Samplers, FiltersAndWrapModesMapToEngineEnums) {
    TempDir dir;
    GltfBuilder g;
    g.samplers = {
        "{}",
        R"({"magFilter":9728,"minFilter":9728,"wrapS":33071,"wrapT":33648})",
        R"({"magFilter":9729,"minFilter":9729})",
        R"({"minFilter":9984})",
        R"({"minFilter":9985})",
        R"({"minFilter":9986})",
        R"({"minFilter":9987})",
    };
    g.images.push_back(pngImage());
    g.textures = {R"({"source":0,"sampler":1})", R"({"source":0})"};
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.samplers.size(), 7u);
    using engine::Filter;
    using engine::MipmapMode;
    using engine::Wrap;
    const auto expect = [&](size_t i, Filter mag, Filter min, MipmapMode mip) {
        EXPECT_EQ(scene.samplers[i].magFilter, mag) << "sampler " << i;
        EXPECT_EQ(scene.samplers[i].minFilter, min) << "sampler " << i;
        EXPECT_EQ(scene.samplers[i].mipmapMode, mip) << "sampler " << i;
    };
    expect(0, Filter::Linear, Filter::Linear, MipmapMode::Linear);
    expect(1, Filter::Nearest, Filter::Nearest, MipmapMode::None);
    expect(2, Filter::Linear, Filter::Linear, MipmapMode::None);
    expect(3, Filter::Linear, Filter::Nearest, MipmapMode::Nearest);
    expect(4, Filter::Linear, Filter::Linear, MipmapMode::Nearest);
    expect(5, Filter::Linear, Filter::Nearest, MipmapMode::Linear);
    expect(6, Filter::Linear, Filter::Linear, MipmapMode::Linear);
    EXPECT_EQ(scene.samplers[0].wrapS, Wrap::Repeat);
    EXPECT_EQ(scene.samplers[0].wrapT, Wrap::Repeat);
    EXPECT_EQ(scene.samplers[1].wrapS, Wrap::ClampToEdge);
    EXPECT_EQ(scene.samplers[1].wrapT, Wrap::MirroredRepeat);
    EXPECT_EQ(scene.textures[0].sampler, 1);
    EXPECT_EQ(scene.textures[1].sampler, -1);
    EXPECT_EQ(scene.textures[0].image, 0);
    EXPECT_EQ(scene.images.size(), 1u);  // shared by both textures
}

TEST(MaterialErrors, MaterialIndexOutOfRange) {
    TempDir dir;
    GltfBuilder g;
    g.materials = {"{}"};
    g.addPositions(kTriangle);
    g.meshes.push_back(R"({"name":"rock","primitives":[{"attributes":{"POSITION":0},"material":4}]})");
    const std::string message = loadTextError(dir, g.json());
    EXPECT_NE(message.find("mesh 0 ('rock') primitive 0: material 4 is out of range (the file has 1)"),
              std::string::npos)
        << message;
}

TEST(MaterialErrors, TextureIndexOutOfRange) {
    TempDir dir;
    GltfBuilder g = withMaterials({R"({"name":"m","occlusionTexture":{"index":3}})"});
    const std::string message = loadTextError(dir, g.json());
    EXPECT_NE(message.find("material 0 ('m') occlusionTexture: texture 3 is out of range (the file has 1)"),
              std::string::npos)
        << message;
}

TEST(MaterialErrors, InvalidValues) {
    TempDir dir;
    expectTextError(dir, withMaterials({R"({"alphaMode":"SOMETIMES"})"}).json(),
                    "material 0 has an invalid alphaMode 'SOMETIMES'");
    expectTextError(dir, withMaterials({R"({"pbrMetallicRoughness":{"baseColorFactor":[1,1,1]}})"}).json(),
                    "`baseColorFactor` parameter in pbrMetallicRoughness must be 4");
    expectTextError(dir,
                    withMaterials({R"({"emissiveTexture":{"index":0,"extensions":
                                      {"KHR_texture_transform":{"offset":[1]}}}})"})
                        .json(),
                    "'offset' is not an array of 2 numbers");
    expectTextError(
        dir, withMaterials({R"({"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":-1}}})"}).json(),
        "KHR_materials_emissive_strength is negative");
}

// glTF allows a texture without `source`: an extension may supply the image,
// or there is none. Materials draw as if they had no such texture.
TEST(Textures, ATextureWithoutSourceIsDroppedWithAWarning) {
    TempDir dir;
    for (const std::string& texture : {std::string(R"({"name":"t"})"),
                                      std::string(R"({"name":"t","extensions":{"KHR_texture_basisu":{"source":0}}})")}) {
        GltfBuilder g;
        g.images.push_back(R"({"uri":"a.ktx2"})");
        g.textures = {texture};
        g.materials = {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})"};
        g.extraMembers = R"("extensionsUsed":["KHR_texture_basisu"])";
        const engine::Scene scene = loadText(dir, g.json());
        ASSERT_EQ(scene.materials.size(), 1u);
        EXPECT_FALSE(scene.materials[0].baseColorTexture.present());
        bool warned = false;
        for (const std::string& w : scene.warnings)
            warned |= w.find("texture 0 ('t') has no PNG, JPEG or WebP source") != std::string::npos &&
                      w.find("materials are drawn without it") != std::string::npos;
        EXPECT_TRUE(warned) << texture;
    }
}

TEST(TextureErrors, ImageAndSamplerIndicesOutOfRange) {
    TempDir dir;
    GltfBuilder g;
    g.images.push_back(pngImage());
    g.textures = {R"({"source":1})"};
    EXPECT_NE(loadTextError(dir, g.json()).find("texture 0: image 1 is out of range (the file has 1)"),
              std::string::npos);
    g.textures = {R"({"source":0,"sampler":0})"};
    EXPECT_NE(loadTextError(dir, g.json()).find("texture 0: sampler 0 is out of range (the file has 0)"),
              std::string::npos);
}

TEST(TextureErrors, InvalidSamplerEnums) {
    TempDir dir;
    GltfBuilder g;
    g.samplers = {R"({"wrapS":1234})"};
    EXPECT_NE(loadTextError(dir, g.json()).find("sampler 0 has an invalid wrap mode 1234"), std::string::npos);
    g.samplers = {R"({"magFilter":9984})"};
    EXPECT_NE(loadTextError(dir, g.json()).find("sampler 0 has an invalid magFilter 9984"), std::string::npos);
    g.samplers = {R"({"minFilter":1})"};
    EXPECT_NE(loadTextError(dir, g.json()).find("sampler 0 has an invalid minFilter 1"), std::string::npos);
}

TEST(Materials, ReflectiveExtraIsReadAndChecked) {
    TempDir dir;
    GltfBuilder g = withMaterials({R"({"extras":{"reflective":true}})", R"({"extras":{"reflective":false}})", "{}"});
    const engine::Scene scene = loadText(dir, g.json());
    EXPECT_EQ(scene.materials[0].reflective, std::optional<bool>(true));
    EXPECT_EQ(scene.materials[1].reflective, std::optional<bool>(false));
    EXPECT_FALSE(scene.materials[2].reflective.has_value());
    const std::string error = loadTextError(dir, withMaterials({R"({"extras":{"reflective":"yes"}})"}).json());
    EXPECT_NE(error.find("extras.reflective"), std::string::npos) << error;
}

TEST(MaterialExtensionLoading, UnlitIorAndSpecularAreRead) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withMaterials({R"({"extensions":{"KHR_materials_unlit":{}}})",
                            R"({"extensions":{"KHR_materials_ior":{"ior":2.4},"KHR_materials_specular":{"specularFactor":0.25,"specularColorFactor":[1,0.5,0]}}})",
                            R"({"extensions":{"KHR_materials_ior":{"ior":0},"KHR_materials_transmission":{"transmissionFactor":0.75}}})", "{}"})
                 .json());
    ASSERT_EQ(scene.materials.size(), 4u);
    EXPECT_TRUE(scene.materials[0].unlit);
    EXPECT_FLOAT_EQ(scene.materials[1].ior, 2.4f);
    EXPECT_FLOAT_EQ(scene.materials[1].specularFactor, 0.25f);
    EXPECT_EQ(scene.materials[1].specularColorFactor, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(scene.materials[2].ior, 0.0f);  // allowed: infinitely dense
    EXPECT_FLOAT_EQ(scene.materials[2].transmissionFactor, 0.75f);
    EXPECT_FALSE(scene.materials[3].unlit);
    EXPECT_FLOAT_EQ(scene.materials[3].ior, 1.5f);
    EXPECT_FLOAT_EQ(scene.materials[3].specularFactor, 1.0f);
}

TEST(MaterialExtensionErrors, ValuesTheExtensionsForbidAreRefused) {
    TempDir dir;
    expectTextError(dir, withMaterials({R"({"extensions":{"KHR_materials_ior":{"ior":0.5}}})"}).json(),
                    "KHR_materials_ior is 0.5, below 1");
    expectTextError(dir,
                    withMaterials({R"({"extensions":{"KHR_materials_transmission":{"transmissionFactor":1.5}}})"}).json(),
                    "transmissionFactor is 1.5, outside 0 to 1");
    expectTextError(dir, withMaterials({R"({"extensions":{"KHR_materials_specular":{"specularFactor":2}}})"}).json(),
                    "specularFactor is 2, outside 0 to 1");
    expectTextError(dir,
                    withMaterials({R"({"extensions":{"KHR_materials_specular":{"specularColorFactor":[1,1]}}})"}).json(),
                    "specularColorFactor is not an array of 3 numbers");
}

// KHR_materials_variants: primitive 0 is red, "blue" makes it blue, "green"
// leaves it red (no mapping) and makes nothing green.
std::string variantsJson(const std::string& mappings = R"([{"material":1,"variants":[0]}])") {
    GltfBuilder g;
    g.materials = {R"({"name":"red"})", R"({"name":"blue"})"};
    g.addMesh(R"("POSITION":)" + std::to_string(g.addPositions(kTriangle)),
              R"("material":0,"extensions":{"KHR_materials_variants":{"mappings":)" + mappings + "}}");
    g.nodes = {R"({"mesh":0})"};
    g.extraMembers =
        R"("extensionsUsed":["KHR_materials_variants"],"extensions":{"KHR_materials_variants":{"variants":[{"name":"blue"},{"name":"green"}]}})";
    return g.json();
}

TEST(MaterialVariants, AVariantSwitchesTheMaterialsItMapsAndOnlyThose) {
    TempDir dir;
    engine::Scene scene = loadText(dir, variantsJson());
    EXPECT_EQ(scene.variants, (std::vector<std::string>{"blue", "green"}));
    EXPECT_TRUE(scene.warnings.empty());
    const engine::Primitive& p = scene.meshes[0].primitives[0];
    EXPECT_EQ(p.material, 0);
    EXPECT_EQ(engine::findVariant(scene, "blue"), std::optional<int>(0));
    EXPECT_EQ(engine::findVariant(scene, "1"), std::optional<int>(1));
    EXPECT_EQ(engine::findVariant(scene, "red"), std::nullopt);
    engine::selectVariant(scene, 0);
    EXPECT_EQ(p.material, 1);
    engine::selectVariant(scene, 1);
    EXPECT_EQ(p.material, 0);
    engine::selectVariant(scene, 0);
    engine::selectVariant(scene, std::nullopt);
    EXPECT_EQ(p.material, 0);
}

TEST(MaterialVariantErrors, MappingsTheExtensionForbidsAreRefused) {
    TempDir dir;
    expectTextError(dir, variantsJson(R"([{"material":1,"variants":[2]}])"), "variant 2 is out of range");
    expectTextError(dir, variantsJson(R"([{"material":5,"variants":[0]}])"), "material 5 is out of range");
    expectTextError(dir, variantsJson(R"([{"material":1,"variants":[0]},{"material":0,"variants":[0]}])"),
                    "maps variant 0 twice");
}

TEST(Materials, ClearcoatFactorsTexturesAndItsOwnNormalMap) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withMaterials({R"({"extensions":{"KHR_materials_clearcoat":{"clearcoatFactor":0.8,
                                  "clearcoatTexture":{"index":0},
                                  "clearcoatRoughnessFactor":0.3,"clearcoatRoughnessTexture":{"index":0,"texCoord":1},
                                  "clearcoatNormalTexture":{"index":0,"scale":0.5,"extensions":
                                      {"KHR_texture_transform":{"scale":[2,2]}}}}}})",
                            "{}"})
                 .json());
    const engine::Material& m = scene.materials.at(0);
    EXPECT_FLOAT_EQ(m.clearcoatFactor, 0.8f);
    EXPECT_FLOAT_EQ(m.clearcoatRoughnessFactor, 0.3f);
    EXPECT_EQ(m.clearcoatTexture.texture, 0);
    EXPECT_EQ(m.clearcoatRoughnessTexture.texCoord, 1);
    EXPECT_EQ(m.clearcoatNormalTexture.texture, 0);
    EXPECT_FLOAT_EQ(m.clearcoatNormalScale, 0.5f);
    EXPECT_FLOAT_EQ(m.clearcoatNormalTexture.transform[0][0], 2.0f);
    // Absent: no layer.
    EXPECT_EQ(scene.materials.at(1).clearcoatFactor, 0.0f);
    EXPECT_FALSE(scene.materials.at(1).clearcoatNormalTexture.present());
}

TEST(MaterialErrors, ClearcoatOutsideItsRangeIsRefused) {
    TempDir dir;
    expectTextError(dir, withMaterials({R"({"extensions":{"KHR_materials_clearcoat":{"clearcoatFactor":1.5}}})"}).json(),
                    "KHR_materials_clearcoat clearcoatFactor is 1.5, outside 0 to 1");
    expectTextError(
        dir, withMaterials({R"({"extensions":{"KHR_materials_clearcoat":{"clearcoatNormalTexture":{"index":9}}}})"}).json(),
        "clearcoatNormalTexture");
}

TEST(Materials, VolumeThicknessAndAttenuation) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withMaterials({R"({"extensions":{"KHR_materials_transmission":{"transmissionFactor":1},
                                  "KHR_materials_volume":{"thicknessFactor":0.25,"thicknessTexture":{"index":0},
                                  "attenuationDistance":2,"attenuationColor":[0.5,0.75,1]}}})",
                            R"({"extensions":{"KHR_materials_volume":{"thicknessFactor":1}}})"})
                 .json());
    const engine::Material& m = scene.materials.at(0);
    EXPECT_FLOAT_EQ(m.thicknessFactor, 0.25f);
    EXPECT_EQ(m.thicknessTexture.texture, 0);
    EXPECT_FLOAT_EQ(m.attenuationDistance, 2.0f);
    EXPECT_EQ(m.attenuationColor, glm::vec3(0.5f, 0.75f, 1.0f));
    // Without transmission a volume shows nothing: said, not refused.
    EXPECT_TRUE(hasWarning(scene, "on a material without transmission"));
    // The defaults: a thin wall, no attenuation.
    EXPECT_EQ(engine::Material().attenuationDistance, std::numeric_limits<float>::infinity());
}

TEST(MaterialErrors, VolumeOutsideItsRangeIsRefused) {
    TempDir dir;
    expectTextError(dir, withMaterials({R"({"extensions":{"KHR_materials_volume":{"attenuationDistance":0}}})"}).json(),
                    "attenuationDistance is not positive");
    expectTextError(dir, withMaterials({R"({"extensions":{"KHR_materials_volume":{"thicknessFactor":-1}}})"}).json(),
                    "thicknessFactor is negative");
}

TEST(Materials, SpecularAndTransmissionTextures) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withMaterials({R"({"extensions":{
                "KHR_materials_specular":{"specularTexture":{"index":0},"specularColorTexture":{"index":0,"texCoord":1}},
                "KHR_materials_transmission":{"transmissionFactor":1,"transmissionTexture":{"index":0}}}})"})
                 .json());
    const engine::Material& m = scene.materials.at(0);
    EXPECT_EQ(m.specularTexture.texture, 0);
    EXPECT_EQ(m.specularColorTexture.texCoord, 1);
    EXPECT_EQ(m.transmissionTexture.texture, 0);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}
