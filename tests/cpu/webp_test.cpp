// EXT_texture_webp: a texture's WebP image is preferred over its PNG or
// JPEG fallback and decoded (through the image module) to the pixels it
// holds; WebP headers give the size before anything is decoded.

#include <algorithm>
#include <cstring>

#include "load/image_header.h"
#include "loader_test_support.h"

using namespace loader_test;

namespace {

// A 2x2 lossless WebP (VP8L) of red, green / blue, orange (200, 100, 0) at
// half alpha, written by libwebp's cwebp (`cwebp -lossless -exact grid.pam`);
// its pixels as libwebp's dwebp decodes them, rows top to bottom, straight
// alpha (a translucent colour that premultiplying would change).
const std::vector<uint8_t> kLosslessWebp = {
    0x52, 0x49, 0x46, 0x46, 0x36, 0x00, 0x00, 0x00, 0x57, 0x45, 0x42, 0x50, 0x56, 0x50, 0x38, 0x4c, 0x29, 0x00,
    0x00, 0x00, 0x2f, 0x01, 0x40, 0x00, 0x10, 0x1f, 0x20, 0x10, 0x20, 0x78, 0xf5, 0xbf, 0x60, 0x43, 0x20, 0x90,
    0xe4, 0x6f, 0x36, 0xd5, 0x02, 0x82, 0x22, 0xff, 0x47, 0x13, 0x10, 0x14, 0x5d, 0xb7, 0x5c, 0xe0, 0x17, 0xa7,
    0x84, 0x1b, 0x30, 0x44, 0xf4, 0x3f, 0x04, 0x00};
const std::vector<uint8_t> kLosslessPixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 200, 100, 0, 128};

// A texture whose EXT_texture_webp source is image 1 and whose fallback
// `source` is image 0 (a 1x1 grey PNG).
GltfBuilder webpTexture(const std::vector<uint8_t>& webp, bool required) {
    GltfBuilder g;
    g.images = {R"({"uri":")" + dataUri(encodePng(1, 1, 3, {128, 128, 128}), "image/png") + "\"}",
                R"({"uri":")" + dataUri(webp, "image/webp") + "\"}"};
    g.textures = {R"({"source":0,"extensions":{"EXT_texture_webp":{"source":1}}})"};
    g.materials = {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})"};
    g.extraMembers = required ? R"("extensionsUsed":["EXT_texture_webp"],"extensionsRequired":["EXT_texture_webp"])"
                              : R"("extensionsUsed":["EXT_texture_webp"])";
    return g;
}

engine::gltf::ImageHeader header(const std::vector<uint8_t>& bytes) {
    engine::gltf::EncodedImage encoded;
    encoded.data = bytes.data();
    encoded.size = bytes.size();
    return engine::gltf::readImageHeader(encoded);
}

// "RIFF", a length, "WEBP", then the first chunk's tag, length and `payload`.
std::vector<uint8_t> webpWithChunk(const char* tag, const std::vector<uint8_t>& payload) {
    std::vector<uint8_t> bytes(20 + payload.size(), 0);
    std::memcpy(bytes.data(), "RIFF", 4);
    std::memcpy(bytes.data() + 8, "WEBP", 4);
    std::memcpy(bytes.data() + 12, tag, 4);
    bytes[16] = uint8_t(payload.size());
    std::copy(payload.begin(), payload.end(), bytes.begin() + 20);
    return bytes;
}

}  // namespace

TEST(Webp, TheWebpImageIsPreferredAndDecoded) {
    TempDir dir;
    for (bool required : {false, true}) {
        const engine::Scene scene = loadText(dir, webpTexture(kLosslessWebp, required).json());
        ASSERT_EQ(scene.textures.size(), 1u);
        const engine::Image& image = scene.images.at(size_t(scene.textures[0].image));
        EXPECT_EQ(image.width, 2u);
        EXPECT_EQ(image.height, 2u);
        // OpenImageIO premultiplies and the loader undoes it: exact where
        // opaque, within the 8-bit round trip (one step) where translucent.
        ASSERT_EQ(image.rgba8.size(), kLosslessPixels.size());
        for (size_t i = 0; i < kLosslessPixels.size(); ++i)
            EXPECT_NEAR(image.rgba8[i], kLosslessPixels[i], kLosslessPixels[i | 3] == 255 ? 0 : 1) << "byte " << i;
        // The fallback is not even decoded.
        EXPECT_EQ(scene.images.size(), 1u);
        EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
    }
}

TEST(Webp, HeadersGiveTheSizeOfEachKind) {
    // Lossy: frame tag, start code, 14-bit width and height (here 300 x 200).
    const engine::gltf::ImageHeader lossy =
        header(webpWithChunk("VP8 ", {0xd0, 0x04, 0x00, 0x9d, 0x01, 0x2a, 0x2c, 0x01, 0xc8, 0x00}));
    EXPECT_EQ(lossy.format, engine::gltf::ImageFormat::WebP);
    EXPECT_EQ(lossy.width, 300u);
    EXPECT_EQ(lossy.height, 200u);
    // Lossless: the test image above.
    const engine::gltf::ImageHeader lossless = header(kLosslessWebp);
    EXPECT_EQ(lossless.width, 2u);
    EXPECT_EQ(lossless.height, 2u);
    // Extended: flags, 3 reserved bytes, canvas width - 1 and height - 1 in 24 bits (70000 x 5).
    const engine::gltf::ImageHeader extended =
        header(webpWithChunk("VP8X", {0x10, 0, 0, 0, 0x6f, 0x11, 0x01, 0x04, 0x00, 0x00}));
    EXPECT_EQ(extended.width, 70000u);
    EXPECT_EQ(extended.height, 5u);
    EXPECT_THROW(header(webpWithChunk("ALPH", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0})), engine::gltf::ImageDecodeError);
}

TEST(WebpErrors, AHugeCanvasIsRefusedBeforeDecoding) {
    TempDir dir;
    const std::vector<uint8_t> huge = webpWithChunk("VP8X", {0x10, 0, 0, 0, 0x6f, 0x11, 0x01, 0x6f, 0x11, 0x01});
    expectTextError(dir, webpTexture(huge, true).json(), "is 70000x70000 pixels, more than the 16384 allowed per side");
}

TEST(WebpErrors, CorruptDataIsOneLine) {
    TempDir dir;
    std::vector<uint8_t> corrupt = kLosslessWebp;
    std::fill(corrupt.begin() + 25, corrupt.end(), uint8_t{0xff});  // the header stays readable
    expectTextError(dir, webpTexture(corrupt, true).json(), "cannot be decoded");
}
