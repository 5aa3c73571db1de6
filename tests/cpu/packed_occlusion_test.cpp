// Occlusion packed with metallic-roughness (scene/packed_occlusion.h): which
// materials read both in one fetch, and what the packed image holds.

#include <gtest/gtest.h>

#include "reflect/scene/packed_occlusion.h"

namespace {

// An image whose four channels differ texel by texel and from image to image.
engine::Image patternImage(const char* name, uint32_t width, uint32_t height, uint8_t seed) {
    engine::Image image{name, width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (size_t i = 0; i < image.rgba8.size(); ++i) image.rgba8[i] = uint8_t(i * 7 + seed * 31);
    return image;
}

int addTexture(engine::Scene& scene, engine::Image image, int sampler = -1) {
    scene.images.push_back(std::move(image));
    scene.textures.push_back({int(scene.images.size() - 1), sampler});
    return int(scene.textures.size() - 1);
}

engine::Material ormMaterial(int metallicRoughness, int occlusion) {
    engine::Material m;
    m.metallicRoughnessTexture.texture = metallicRoughness;
    m.occlusionTexture.texture = occlusion;
    return m;
}

TEST(PackedOcclusion, SeparateImagesBecomeOneWithTheOcclusionInRAndTheRestKept) {
    engine::Scene scene;
    const int mr = addTexture(scene, patternImage("mr", 5, 3, 1));
    const int ao = addTexture(scene, patternImage("ao", 5, 3, 2));
    scene.materials = {ormMaterial(mr, ao), ormMaterial(mr, ao)};
    const engine::Scene before = scene;
    engine::packOcclusion(scene);

    const int packed = scene.materials[0].metallicRoughnessTexture.texture;
    ASSERT_EQ(scene.textures.size(), 3u) << "the pair is packed once for both materials";
    EXPECT_EQ(packed, 2);
    for (const engine::Material& m : scene.materials) {
        EXPECT_TRUE(m.occlusionInMetallicRoughness);
        EXPECT_EQ(m.metallicRoughnessTexture.texture, packed);
        EXPECT_EQ(m.occlusionTexture.texture, packed);
    }
    const engine::Image& image = scene.images[size_t(scene.textures[size_t(packed)].image)];
    ASSERT_EQ(image.rgba8.size(), 5u * 3 * 4);
    for (size_t i = 0; i < image.rgba8.size(); i += 4) {
        EXPECT_EQ(image.rgba8[i], before.images[1].rgba8[i]) << "R is the occlusion's R";
        for (size_t c = 1; c < 4; ++c) EXPECT_EQ(image.rgba8[i + c], before.images[0].rgba8[i + c]);
    }
    EXPECT_EQ(scene.images[0].rgba8, before.images[0].rgba8) << "the source images stay as they were";
    EXPECT_EQ(scene.images[1].rgba8, before.images[1].rgba8);
}

TEST(PackedOcclusion, OneImageAlreadyPackedIsReadOnceWithoutANewImage) {
    engine::Scene scene;
    const int orm = addTexture(scene, patternImage("orm", 4, 4, 3));
    scene.textures.push_back(scene.textures[size_t(orm)]);  // the same image through a texture of its own
    scene.materials = {ormMaterial(orm, orm), ormMaterial(orm, 1)};
    engine::packOcclusion(scene);
    EXPECT_EQ(scene.images.size(), 1u);
    for (const engine::Material& m : scene.materials) {
        EXPECT_TRUE(m.occlusionInMetallicRoughness);
        EXPECT_EQ(m.occlusionTexture.texture, orm);
    }
}

TEST(PackedOcclusion, TexturesReadDifferentlyStayApart) {
    engine::Scene scene;
    scene.samplers.resize(1);
    const int mr = addTexture(scene, patternImage("mr", 4, 4, 1));
    const int ao = addTexture(scene, patternImage("ao", 4, 4, 2));
    const int aoSampled = addTexture(scene, patternImage("ao sampled", 4, 4, 2), 0);
    const int aoSmaller = addTexture(scene, patternImage("ao smaller", 2, 4, 2));
    engine::Material otherSet = ormMaterial(mr, ao);
    otherSet.occlusionTexture.texCoord = 1;
    engine::Material otherTransform = ormMaterial(mr, ao);
    otherTransform.occlusionTexture.transform[2] = glm::vec3(0.5f, 0.0f, 1.0f);
    engine::Material noOcclusion = ormMaterial(mr, -1);
    scene.materials = {otherSet, otherTransform, ormMaterial(mr, aoSampled), ormMaterial(mr, aoSmaller), noOcclusion};
    engine::Scene undecoded = scene;
    const std::vector<engine::Material> before = scene.materials;
    engine::packOcclusion(scene);
    EXPECT_EQ(scene.images.size(), 4u);
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        EXPECT_FALSE(scene.materials[i].occlusionInMetallicRoughness) << i;
        EXPECT_EQ(scene.materials[i].occlusionTexture.texture, before[i].occlusionTexture.texture) << i;
        EXPECT_EQ(scene.materials[i].metallicRoughnessTexture.texture, mr) << i;
    }

    // Pixels that are not (or no longer) decoded cannot be packed.
    undecoded.materials = {ormMaterial(mr, ao)};
    undecoded.images[size_t(ao)].rgba8.clear();
    engine::packOcclusion(undecoded);
    EXPECT_FALSE(undecoded.materials[0].occlusionInMetallicRoughness);
    EXPECT_EQ(undecoded.images.size(), 4u);
}

}  // namespace
