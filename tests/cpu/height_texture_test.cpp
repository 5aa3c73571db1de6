// Materials authored from height maps: extras.heightTexture becomes a
// derived normal map at load time.

#include "loader_test_support.h"
#include "reflect/load/height_to_normal.h"

using namespace loader_test;

namespace {

// A 4x4 grey ramp rising to the right.
std::vector<uint8_t> rampPixels() {
    std::vector<uint8_t> grey;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) grey.push_back(uint8_t(x * 60));
    return grey;
}

GltfBuilder withHeightMaterials(const std::vector<std::string>& materials) {
    GltfBuilder g;
    g.images.push_back(R"({"uri":")" + dataUri(encodePng(4, 4, 1, rampPixels()), "image/png") + "\"}");
    g.textures.push_back(R"({"source":0})");
    g.materials = materials;
    return g;
}

TEST(HeightTexture, BecomesTheNormalMapTheToolWouldMake) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withHeightMaterials({R"({"extras":{"heightTexture":{"index":0,"strength":3,"texCoord":1}}})"}).json());
    const engine::Material& m = scene.materials.at(0);
    ASSERT_TRUE(m.normalTexture.present());
    EXPECT_EQ(m.normalTexture.texCoord, 1);
    EXPECT_EQ(m.normalScale, 1.0f);
    const engine::Image& normals = scene.images.at(size_t(scene.textures.at(m.normalTexture.texture).image));
    // The default sampler repeats, so the conversion wraps at the borders.
    const engine::Image expected = engine::heightToNormalMap(scene.images.at(0), 3.0f, engine::HeightBorder::Wrap);
    EXPECT_EQ(normals.width, 4u);
    EXPECT_TRUE(normals.rgba8 == expected.rgba8);
    EXPECT_LT(normals.rgba8[0], 128) << "a ramp rising to the right leans its normals left";
}

TEST(HeightTexture, MaterialsSharingAHeightMapShareItsNormalMap) {
    TempDir dir;
    const std::string material = R"({"extras":{"heightTexture":{"index":0,"strength":2}}})";
    const engine::Scene scene = loadText(dir, withHeightMaterials({material, material}).json());
    EXPECT_EQ(scene.materials.at(0).normalTexture.texture, scene.materials.at(1).normalTexture.texture);
    EXPECT_EQ(scene.images.size(), 2u);  // the height map and one derived normal map
}

TEST(HeightTexture, ANormalTextureWinsWithAWarning) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withHeightMaterials({R"({"normalTexture":{"index":0},"extras":{"heightTexture":{"index":0}}})"}).json());
    EXPECT_EQ(scene.materials.at(0).normalTexture.texture, 0);
    EXPECT_FALSE(scene.materials.at(0).heightTexture.present());
    ASSERT_FALSE(scene.warnings.empty());
    EXPECT_NE(scene.warnings[0].find("heightTexture"), std::string::npos) << scene.warnings[0];
}

TEST(HeightTexture, MalformedReferencesAreErrors) {
    TempDir dir;
    expectTextError(dir, withHeightMaterials({R"({"extras":{"heightTexture":{"index":5}}})"}).json(), "texture");
    expectTextError(dir, withHeightMaterials({R"({"extras":{"heightTexture":{"strength":2}}})"}).json(), "no index");
    expectTextError(dir, withHeightMaterials({R"({"extras":{"heightTexture":7}})"}).json(), "not an object");
}

}  // namespace
