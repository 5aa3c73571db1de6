// What a scene's upload holds in memory: decoded pixels go once uploaded,
// and staging stays within its two slots however large the textures are,
// without changing what is drawn.

#include <cstdint>
#include <set>

#include <gtest/gtest.h>

#include "reflect/image/mip_chain.h"
#include "reflect/output/headless.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/upload/gpu_scene.h"
#include "scene_builder.h"
#include "validation.h"

namespace {

// Texels that differ everywhere, so that a row staged at the wrong place or
// a mip level built from the wrong level shows in the picture.
engine::Image noiseImage(const char* name, uint32_t width, uint32_t height, uint32_t seed) {
    engine::Image image{name, width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (uint8_t& byte : image.rgba8) byte = uint8_t((seed = seed * 1664525u + 1013904223u) >> 24);
    return image;
}

// Two textured quads, one far smaller on screen than its texture (sampling
// its small mip levels), one filling half the frame (the large ones); the
// square image is sampled in both colour spaces, as two GPU images.
engine::Scene texturedScene() {
    test::SceneBuilder b;
    const int wide = b.addTexture(noiseImage("wide", 1000, 300, 1));
    const int square = b.addTexture(noiseImage("square", 512, 512, 2));
    engine::Material near = test::emissiveMaterial(glm::vec3(1.0f));
    near.emissiveTexture.texture = wide;
    near.occlusionTexture.texture = square;
    engine::Material far = test::emissiveMaterial(glm::vec3(1.0f));
    far.emissiveTexture.texture = square;
    far.baseColorTexture.texture = wide;
    b.addQuad({-0.5f, 0, 0}, 1.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(near));
    b.addQuad({0.6f, 0, 0}, 0.1f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(far));
    b.addNoLight();
    return b.build();
}

engine::Pixels renderWithStaging(const engine::Scene& scene, VkDeviceSize slotBytes, VkDeviceSize* stagingBytes) {
    engine::Context& context = test::sharedContext();
    engine::Renderer renderer(context, VK_SAMPLE_COUNT_1_BIT);
    engine::RenderTarget target(context, 96, 48, VK_SAMPLE_COUNT_1_BIT);
    engine::GpuSceneOptions options;
    options.stagingSlotBytes = slotBytes;
    engine::GpuScene gpu(context, scene, options);
    *stagingBytes = gpu.stagingBytes();
    engine::LiveScene live(context, std::move(gpu));
    const engine::View view = engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 0.8f, 2.0f, 0.1f, 10.0f);
    return engine::renderToPixels(context, renderer, live, target, view, {});
}

TEST(UploadMemory, DecodedPixelsAreReleasedOnceUploadedAndTheirSizesStay) {
    engine::Context& context = test::sharedContext();
    const engine::GpuScene gpu(context, texturedScene());
    ASSERT_EQ(gpu.scene().images.size(), 2u);
    for (const engine::Image& image : gpu.scene().images) {
        EXPECT_TRUE(image.rgba8.empty()) << image.name;
        EXPECT_EQ(image.rgba8.capacity(), 0u) << image.name << ": the memory itself is to go, not only the size";
    }
    EXPECT_EQ(gpu.scene().images[0].width, 1000u);
    EXPECT_EQ(gpu.scene().images[0].height, 300u);
    EXPECT_EQ(gpu.scene().images[1].width, 512u);
    EXPECT_VALIDATION_SILENT();
}

TEST(UploadMemory, StagingStaysWithinTwoSlotsAndTheImageIsTheSameAsThroughOneLargeSlot) {
    const engine::Scene scene = texturedScene();
    // One slot larger than every mip chain: each image goes in one piece.
    VkDeviceSize largeStaging = 0;
    const engine::Pixels whole = renderWithStaging(scene, VkDeviceSize(8) << 20, &largeStaging);
    // Slots of 5 KiB: a row of the wide image (4000 bytes) at a time, level 0
    // of either image in hundreds of pieces, small levels sharing a slot.
    VkDeviceSize smallStaging = 0;
    const engine::Pixels pieces = renderWithStaging(scene, 5 << 10, &smallStaging);
    EXPECT_EQ(smallStaging, VkDeviceSize(2 * (5 << 10)));
    EXPECT_LT(smallStaging, engine::mipChainBytes(engine::mipLayout(1000, 300)))
        << "staging must not need room for a whole image";
    // The textures show: a wrong texel would change the picture.
    const std::set<uint32_t> colours = [&] {
        std::set<uint32_t> c;
        for (size_t i = 0; i < whole.rgba.size(); i += 4)
            c.insert(uint32_t(whole.rgba[i]) << 16 | uint32_t(whole.rgba[i + 1]) << 8 | whole.rgba[i + 2]);
        return c;
    }();
    EXPECT_GT(colours.size(), 200u);
    ASSERT_EQ(whole.rgba.size(), pieces.rgba.size());
    EXPECT_TRUE(whole.rgba == pieces.rgba) << "staging in pieces changed what is drawn";

    // A slot smaller than a row grows to one row: pieces are whole rows.
    VkDeviceSize tinyStaging = 0;
    const engine::Pixels rows = renderWithStaging(scene, 64, &tinyStaging);
    EXPECT_EQ(tinyStaging, VkDeviceSize(2 * 1000 * 4));
    EXPECT_TRUE(whole.rgba == rows.rgba);
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
