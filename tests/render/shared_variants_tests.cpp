// Materials sharing mesh pipelines (upload/shared_variants.h): which share,
// and that a material looks the same whether or not it shares a pipeline
// that samples textures it lacks.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "reflect/upload/gpu_scene.h"
#include "scene_builder.h"
#include "test_support.h"
#include "upload/shared_variants.h"
#include "validation.h"

namespace {

using engine::MaterialTextures;
using engine::TextureKey;
namespace gpu = engine::gpu;

constexpr int32_t bit(int slot) { return 1 << slot; }

VkSampler fakeSampler(uintptr_t n) { return reinterpret_cast<VkSampler>(n); }

MaterialTextures withTextures(std::initializer_list<std::pair<int, TextureKey>> textures,
                              int32_t alphaMode = gpu::kAlphaOpaque) {
    MaterialTextures m;
    m.variant.alphaMode = alphaMode;
    for (const auto& [slot, key] : textures) {
        m.variant.textures |= bit(slot);
        m.sampled[size_t(slot)] = key;
    }
    return m;
}

TEST(SharedVariants, MaterialsShareWhereTheirTexturesAgreeInSamplerAndShape) {
    const TextureKey repeat{fakeSampler(1)};
    const TextureKey clamp{fakeSampler(2)};
    TextureKey oddSized = repeat;
    oddSized.powerOfTwoWidth = false;
    std::vector<MaterialTextures> materials = {
        withTextures({{gpu::kTexBaseColor, repeat}}),                   // 0
        withTextures({{gpu::kTexNormal, repeat}}),                      // 1: with 0
        withTextures({}),                                               // 2: with 0
        withTextures({{gpu::kTexBaseColor, repeat}}),                   // 3: with 0 (and see below)
        withTextures({{gpu::kTexNormal, clamp}}),                       // 4: its normal map's sampler differs
        withTextures({{gpu::kTexBaseColor, oddSized}}),                 // 5: 0 would need an odd-sized stand-in
        withTextures({{gpu::kTexBaseColor, repeat}}, gpu::kAlphaMask),  // 6: another alpha mode
        withTextures({{gpu::kTexEmissive, clamp}}),                     // 7: with 0, its stand-ins clamp
        withTextures({{gpu::kTexOcclusion, repeat}}),                   // 8: with 4, as...
    };
    // ...3 binds an occlusion it does not sample (packed into metallic-roughness).
    materials[3].unsampled = bit(gpu::kTexOcclusion);
    const std::vector<engine::SharedVariant> shared = engine::shareVariants(materials);
    ASSERT_EQ(shared.size(), materials.size());

    const int32_t first = bit(gpu::kTexBaseColor) | bit(gpu::kTexNormal) | bit(gpu::kTexEmissive);
    for (size_t i : {0u, 1u, 2u, 3u, 7u}) EXPECT_EQ(shared[i].variant, shared[0].variant) << "material " << i;
    EXPECT_EQ(shared[0].variant.textures, first);
    EXPECT_EQ(shared[4].variant.textures, bit(gpu::kTexNormal) | bit(gpu::kTexOcclusion));
    EXPECT_EQ(shared[8].variant, shared[4].variant);
    EXPECT_EQ(shared[5].variant.textures, bit(gpu::kTexBaseColor));
    EXPECT_EQ(shared[6].variant.textures, bit(gpu::kTexBaseColor));
    EXPECT_EQ(shared[6].variant.alphaMode, gpu::kAlphaMask);

    // Stand-ins take the sampler their pipeline's other materials use there.
    EXPECT_FALSE(shared[0].standsIn(gpu::kTexBaseColor));
    EXPECT_EQ(shared[0].standInSamplers[gpu::kTexNormal], repeat.sampler);
    EXPECT_EQ(shared[0].standInSamplers[gpu::kTexEmissive], clamp.sampler);
    EXPECT_EQ(shared[1].standInSamplers[gpu::kTexBaseColor], repeat.sampler);
    EXPECT_EQ(shared[2].standInSamplers[gpu::kTexNormal], repeat.sampler);
    EXPECT_FALSE(shared[3].standsIn(gpu::kTexOcclusion));
    EXPECT_EQ(shared[7].standInSamplers[gpu::kTexBaseColor], repeat.sampler);
    EXPECT_EQ(shared[4].standInSamplers[gpu::kTexOcclusion], repeat.sampler);
    EXPECT_EQ(shared[8].standInSamplers[gpu::kTexNormal], clamp.sampler);
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) EXPECT_FALSE(shared[5].standsIn(slot)) << slot;
}

engine::Image solid(uint8_t r, uint8_t g, uint8_t b) {
    engine::Image image{"solid", 4, 4, {}};
    for (int i = 0; i < 16; ++i) image.rgba8.insert(image.rgba8.end(), {r, g, b, 255});
    return image;
}

// Four lit quads without textures: plain, clear-coated, glass with a
// body, and with a specular texture; with `sharers` also quads out of view
// whose materials have the textures those lack.
engine::Scene plainQuads(bool sharers) {
    test::SceneBuilder b;
    engine::Material plain;
    plain.baseColorFactor = {0.8f, 0.3f, 0.2f, 1.0f};
    plain.metallicFactor = 0.3f;
    plain.roughnessFactor = 0.45f;
    plain.emissiveFactor = {0.05f, 0.1f, 0.0f};
    engine::Material coated = plain;
    coated.clearcoatFactor = 0.8f;
    coated.clearcoatRoughnessFactor = 0.2f;
    engine::Material glass = plain;
    glass.transmissionFactor = 0.6f;
    glass.thicknessFactor = 0.3f;
    glass.attenuationDistance = 0.5f;
    glass.attenuationColor = {0.9f, 0.5f, 0.3f};
    engine::Material specular = plain;
    specular.specularFactor = 0.7f;
    specular.specularColorFactor = {0.6f, 0.9f, 0.8f};
    specular.specularTexture.texture = b.addTexture(engine::Image{"specular", 4, 4, std::vector<uint8_t>(64, 170)});
    const glm::vec3 tilted = glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f));
    b.addQuad({-0.75f, 0, 0}, 0.45f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(plain));
    b.addQuad({-0.25f, 0, 0}, 0.45f, tilted, {1, 0, -0.3f}, b.addMaterial(coated));
    b.addQuad({0.25f, 0, 0}, 0.45f, tilted, {1, 0, -0.3f}, b.addMaterial(glass));
    b.addQuad({0.75f, 0, 0}, 0.45f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(specular));
    if (sharers) {
        engine::Material textured = plain;
        textured.baseColorTexture.texture = b.addTexture(solid(200, 180, 160));
        textured.metallicRoughnessTexture.texture = b.addTexture(solid(0, 200, 100));
        textured.normalTexture.texture = b.addTexture(solid(160, 128, 230));
        textured.emissiveTexture.texture = b.addTexture(solid(90, 90, 90));
        engine::Material occluded = plain;
        occluded.occlusionTexture.texture = b.addTexture(solid(100, 0, 0));
        engine::Material coatedNormal = coated;
        coatedNormal.clearcoatTexture.texture = b.addTexture(solid(150, 0, 0));
        coatedNormal.clearcoatRoughnessTexture.texture = b.addTexture(solid(0, 120, 0));
        coatedNormal.clearcoatNormalTexture.texture = b.addTexture(solid(100, 150, 240));
        engine::Material texturedGlass = glass;
        texturedGlass.transmissionTexture.texture = b.addTexture(solid(120, 0, 0));
        texturedGlass.thicknessTexture.texture = b.addTexture(solid(0, 90, 0));
        engine::Material specularColour = specular;
        specularColour.specularTexture = {};
        specularColour.specularColorTexture.texture = b.addTexture(solid(200, 100, 50));
        for (const engine::Material& m : {textured, occluded, coatedNormal, texturedGlass, specularColour})
            b.addQuad({0, 0, 50}, 1.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));  // behind the camera
    }
    b.addDirectionalLight(glm::normalize(glm::vec3(-0.5f, -0.3f, -1.0f)), 2.0f);
    return b.build();
}

TEST(SharedVariants, AMaterialLooksTheSameWhetherItSharesAPipelineOrNot) {
    const engine::Scene alone = plainQuads(false);
    const engine::Scene sharing = plainQuads(true);
    {
        // The shared pipelines sample what the plain materials lack.
        engine::GpuSceneOptions options;
        options.sharedPipelines = true;
        const engine::GpuScene gpu(test::sharedContext(), sharing, options);
        const int32_t five = bit(gpu::kTexBaseColor) | bit(gpu::kTexMetallicRoughness) | bit(gpu::kTexNormal) |
                             bit(gpu::kTexOcclusion) | bit(gpu::kTexEmissive);
        EXPECT_EQ(gpu.materialVariant(0).textures, five);
        EXPECT_EQ(gpu.materialVariant(0), gpu.materialVariant(4));
        EXPECT_EQ(gpu.materialVariant(0), gpu.materialVariant(5));
        EXPECT_EQ(gpu.materialVariant(1).textures,
                  bit(gpu::kTexClearcoat) | bit(gpu::kTexClearcoatRoughness) | bit(gpu::kTexClearcoatNormal));
        EXPECT_EQ(gpu.materialVariant(1), gpu.materialVariant(6));
        EXPECT_EQ(gpu.materialVariant(2).textures, bit(gpu::kTexTransmission) | bit(gpu::kTexThickness));
        EXPECT_EQ(gpu.materialVariant(2), gpu.materialVariant(7));
        EXPECT_EQ(gpu.materialVariant(3).textures, bit(gpu::kTexSpecular) | bit(gpu::kTexSpecularColor));
        EXPECT_EQ(gpu.materialVariant(3), gpu.materialVariant(8));
        EXPECT_EQ(gpu.materialVariants().size(), 4u);
        // Unasked, each material keeps a pipeline of its own.
        const engine::GpuScene own(test::sharedContext(), sharing);
        EXPECT_EQ(own.materialVariant(0).textures, 0);
        EXPECT_EQ(own.materialVariants().size(), 9u);
    }
    const engine::View view =
        engine::viewLookAt({0, 0, 1.25f}, {0, 0, 0}, {0, 1, 0}, glm::radians(45.0f), 2.0f, 0.1f, 20.0f);
    // The quads' centres, in a 128x64 image, each unlike the background.
    {
        const engine::Pixels shaded = test::render(alone, view, test::RenderRequest{128, 64});
        const glm::vec3 background = test::pixelBytes(shaded, 64, 2);
        for (uint32_t x : {18u, 49u, 79u, 110u})
            EXPECT_GT(glm::length(test::pixelBytes(shaded, x, 32) - background), 30.0f) << "quad at x " << x;
    }
    using engine::DebugView;
    for (DebugView debugView : {DebugView::None, DebugView::NormalTexel, DebugView::Normal,
                                DebugView::MetallicRoughness, DebugView::Occlusion, DebugView::Emissive,
                                DebugView::Clearcoat, DebugView::ClearcoatNormal, DebugView::Transmission}) {
        test::RenderRequest request;
        request.width = 128;
        request.height = 64;
        request.settings.debugView = debugView;
        const engine::Pixels expected = test::render(alone, view, request);
        request.upload.sharedPipelines = true;
        const engine::Pixels actual = test::render(sharing, view, request);
        ASSERT_EQ(actual.rgba.size(), expected.rgba.size());
        size_t differing = 0;
        for (size_t i = 0; i < actual.rgba.size(); ++i) differing += actual.rgba[i] != expected.rgba[i];
        EXPECT_EQ(differing, 0u) << "debug view " << int(debugView);
        if (differing > 0) {
            const std::filesystem::path out =
                test::outputDir("shared_variants_debug_view_" + std::to_string(int(debugView)));
            engine::writeImage(out / "alone.png", expected);
            engine::writeImage(out / "sharing.png", actual);
        }
    }
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
