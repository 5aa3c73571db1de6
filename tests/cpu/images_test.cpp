// Image decoding: channel layouts, where the bytes come from, and images
// that are missing, corrupt, too large or of a format glTF does not allow.

#include "jpeg_fixture.h"
#include "loader_test_support.h"

using namespace loader_test;

namespace {

// One texture per image, in image order.
GltfBuilder withImages(const std::vector<std::string>& images) {
    GltfBuilder g;
    g.images = images;
    for (size_t i = 0; i < images.size(); ++i) g.textures.push_back(R"({"source":)" + std::to_string(i) + "}");
    return g;
}

std::string embedded(const std::vector<uint8_t>& png) { return R"({"uri":")" + dataUri(png, "image/png") + "\"}"; }

// An image stored in a bufferView of the builder's buffer.
std::string inBufferView(GltfBuilder& g, const std::vector<uint8_t>& bytes, const std::string& mimeType) {
    const size_t offset = g.bin.append(bytes);
    const int view = g.addView(offset, bytes.size());
    return R"({"bufferView":)" + std::to_string(view) + R"(,"mimeType":")" + mimeType + "\"}";
}

const std::vector<uint8_t> kRedGreen = encodePng(2, 1, 3, {255, 0, 0, 0, 255, 0});

void expectRedGreen(const engine::Image& image) {
    ASSERT_EQ(image.width, 2u);
    ASSERT_EQ(image.height, 1u);
    EXPECT_EQ(image.rgba8, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255}));
}

}  // namespace

TEST(Images, EveryPngChannelLayoutBecomesRgba) {
    TempDir dir;
    const GltfBuilder g = withImages({
        embedded(encodePng(2, 1, 1, {10, 200})),
        embedded(encodePng(2, 1, 2, {10, 20, 30, 40})),
        embedded(encodePng(1, 2, 3, {1, 2, 3, 4, 5, 6})),
        embedded(encodePng(2, 1, 4, {200, 100, 50, 0, 1, 2, 3, 128})),
    });
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.images.size(), 4u);
    EXPECT_EQ(scene.images[0].rgba8, (std::vector<uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
    EXPECT_EQ(scene.images[1].rgba8, (std::vector<uint8_t>{10, 10, 10, 20, 30, 30, 30, 40}));
    // Rows top to bottom.
    EXPECT_EQ(scene.images[2].width, 1u);
    EXPECT_EQ(scene.images[2].height, 2u);
    EXPECT_EQ(scene.images[2].rgba8, (std::vector<uint8_t>{1, 2, 3, 255, 4, 5, 6, 255}));
    // Straight alpha: colour under alpha 0 survives.
    EXPECT_EQ(scene.images[3].rgba8, (std::vector<uint8_t>{200, 100, 50, 0, 1, 2, 3, 128}));
}

TEST(Images, DecodesJpeg) {
    TempDir dir;
    const engine::Scene scene =
        loadText(dir, withImages({R"({"uri":")" + dataUri(kRedBlueJpeg, "image/jpeg") + "\"}"}).json());
    ASSERT_EQ(scene.images.size(), 1u);
    const engine::Image& image = scene.images[0];
    ASSERT_EQ(image.width, 16u);
    ASSERT_EQ(image.height, 8u);
    const auto pixel = [&](size_t x, size_t y) { return &image.rgba8[(y * image.width + x) * 4]; };
    for (size_t y : {size_t{0}, size_t{7}}) {
        const uint8_t* red = pixel(1, y);
        EXPECT_GT(red[0], 230);
        EXPECT_LT(red[1], 25);
        EXPECT_LT(red[2], 25);
        EXPECT_EQ(red[3], 255);
        const uint8_t* blue = pixel(14, y);
        EXPECT_LT(blue[0], 25);
        EXPECT_LT(blue[1], 25);
        EXPECT_GT(blue[2], 230);
        EXPECT_EQ(blue[3], 255);
    }
}

TEST(Images, ExternalFileBufferViewAndGlb) {
    TempDir dir;
    dir.write("red green.png", kRedGreen);
    GltfBuilder g;
    const std::string viewImage = inBufferView(g, kRedGreen, "image/png");
    g.images = {R"({"uri":"red%20green.png"})", viewImage};
    g.images[1].insert(1, R"("name":"stored",)");
    g.textures = {R"({"source":0})", R"({"source":1})"};
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.images.size(), 2u);
    expectRedGreen(scene.images[0]);
    expectRedGreen(scene.images[1]);
    EXPECT_EQ(scene.images[0].name, "red%20green.png");
    EXPECT_EQ(scene.images[1].name, "stored");

    const engine::Scene fromGlb = engine::loadScene(dir.write("scene.glb", encodeGlb(g.glbJson(), g.bin.bytes())));
    ASSERT_EQ(fromGlb.images.size(), 2u);
    expectRedGreen(fromGlb.images[1]);
}

TEST(Images, BytesDecideTheFormatOverTheMimeType) {
    TempDir dir;
    GltfBuilder g;
    g.images = {inBufferView(g, kRedGreen, "image/jpeg")};
    g.textures = {R"({"source":0})"};
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.images.size(), 1u);
    expectRedGreen(scene.images[0]);
    EXPECT_EQ(scene.images[0].name, "image 0");  // neither a name nor a URI
}

TEST(Images, OnlyImagesUsedByTexturesAreDecoded) {
    TempDir dir;
    GltfBuilder g;
    g.images = {R"({"uri":")" + dataUri({1, 2, 3, 4}, "image/png") + "\"}", embedded(kRedGreen)};
    g.textures = {R"({"source":1})"};
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.textures[0].image, 0);
    expectRedGreen(scene.images[0]);
}

TEST(Images, ManyImagesKeepTheirOrder) {
    TempDir dir;
    GltfBuilder g;
    for (int i = 0; i < 12; ++i) {
        const auto v = static_cast<uint8_t>(i * 10);
        g.images.push_back(
            embedded(encodePng(3 + static_cast<uint32_t>(i), 2, 1, std::vector<uint8_t>(size_t(6 + 2 * i), v))));
    }
    // Textures use the images backwards: Scene::images follows first use.
    for (int i = 11; i >= 0; --i) g.textures.push_back(R"({"source":)" + std::to_string(i) + "}");
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.images.size(), 12u);
    for (int k = 0; k < 12; ++k) {
        const int source = 11 - k;
        EXPECT_EQ(scene.textures[static_cast<size_t>(k)].image, k);
        const engine::Image& image = scene.images[static_cast<size_t>(k)];
        EXPECT_EQ(image.width, 3u + static_cast<uint32_t>(source));
        EXPECT_EQ(image.rgba8[0], source * 10);
        EXPECT_EQ(image.rgba8.size(), size_t{image.width} * image.height * 4);
    }
}

TEST(ImageErrors, GarbageBytesNamedPng) {
    TempDir dir;
    dir.write("bad.png", std::vector<uint8_t>{'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g', 0, 1, 2, 3});
    const std::string message = loadTextError(dir, withImages({R"({"uri":"bad.png"})"}).json());
    EXPECT_NE(message.find("image 0 ('bad.png') cannot be decoded"), std::string::npos) << message;
}

TEST(ImageErrors, PngSignatureFollowedByGarbage) {
    TempDir dir;
    std::vector<uint8_t> bytes = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    for (int i = 0; i < 200; ++i) bytes.push_back(static_cast<uint8_t>(i * 37 + 11));
    expectTextError(dir, withImages({embedded(bytes)}).json(), "image 0 cannot be decoded: no PNG header");
}

TEST(ImageErrors, PngWithAValidHeaderAndGarbagePixels) {
    TempDir dir;
    std::vector<uint8_t> png = encodePng(8, 8, 3, std::vector<uint8_t>(8 * 8 * 3, 9));
    for (size_t i = 41; i < png.size() - 12; ++i) png[i] = static_cast<uint8_t>(i * 37 + 11);  // inside IDAT
    expectTextError(dir, withImages({embedded(png)}).json(), "image 0 cannot be decoded: ");
}

TEST(ImageErrors, TruncatedPng) {
    TempDir dir;
    std::vector<uint8_t> png = encodePng(64, 64, 4, std::vector<uint8_t>(64 * 64 * 4, 7));
    png.resize(png.size() / 2);
    expectTextError(dir, withImages({embedded(png)}).json(), "image 0 cannot be decoded");
}

TEST(ImageErrors, MissingImageFile) {
    TempDir dir;
    const std::string message = loadTextError(dir, withImages({R"({"uri":"missing.png"})"}).json());
    EXPECT_NE(message.find("image 0 ('missing.png') cannot be read"), std::string::npos) << message;
}

TEST(ImageErrors, ImageFileOutsideTheFolderIsNotFoundInTheWorkingDirectory) {
    TempDir dir;
    TempDir elsewhere;
    elsewhere.write("found.png", kRedGreen);
    const auto previous = std::filesystem::current_path();
    std::filesystem::current_path(elsewhere.path());
    const std::string message = loadTextError(dir, withImages({R"({"uri":"found.png"})"}).json());
    std::filesystem::current_path(previous);
    EXPECT_NE(message.find("image 0 ('found.png') cannot be read"), std::string::npos) << message;
}

TEST(ImageErrors, OversizedHeaderIsRejectedBeforeDecoding) {
    TempDir dir;
    const std::string message = loadTextError(dir, withImages({embedded(pngClaimingSize(100000, 100000))}).json());
    EXPECT_NE(message.find("image 0 is 100000x100000 pixels, more than the 16384 allowed per side"), std::string::npos)
        << message;
}

TEST(ImageErrors, JpegFrameHeaderClaimingAHugeImage) {
    TempDir dir;
    std::vector<uint8_t> jpeg = kRedBlueJpeg;
    // SOF0: FF C0, length (2), precision (1), height (2), width (2).
    size_t sof = 2;
    while (!(jpeg[sof] == 0xff && jpeg[sof + 1] == 0xc0)) ++sof;
    jpeg[sof + 5] = jpeg[sof + 7] = 60000 >> 8;
    jpeg[sof + 6] = jpeg[sof + 8] = 60000 & 0xff;
    expectTextError(dir, withImages({R"({"uri":")" + dataUri(jpeg, "image/jpeg") + "\"}"}).json(),
                    "image 0 is 60000x60000 pixels, more than the 16384 allowed per side");
}

TEST(ImageErrors, JpegWithoutFrameHeader) {
    TempDir dir;
    // SOI, the JFIF segment, then a scan before any frame.
    std::vector<uint8_t> jpeg = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x06, 'J', 'F', 'I', 'F',
                                 0xff, 0xda, 0x00, 0x08, 1,    2,    3,   4,   5,   6};
    expectTextError(dir, withImages({R"({"uri":")" + dataUri(jpeg, "image/jpeg") + "\"}"}).json(),
                    "image 0 cannot be decoded: no JPEG frame header");
    jpeg.resize(3);
    expectTextError(dir, withImages({R"({"uri":")" + dataUri(jpeg, "image/jpeg") + "\"}"}).json(),
                    "image 0 cannot be decoded: no JPEG frame header");
}

TEST(ImageErrors, DecodedImagesShareAMemoryBudget) {
    TempDir dir;
    // Four claim 1 GiB each, the fifth passes the 4 GiB budget; checked from
    // the headers, before any pixel memory is taken. Each holds the 1 MiB
    // that deflate needs at least for 1 GiB, so that it is not refused alone.
    const std::string bomb = embedded(pngClaimingSize(16384, 16384, 1100000));
    const std::string message = loadTextError(dir, withImages({bomb, bomb, bomb, bomb, bomb}).json());
    EXPECT_NE(message.find("image 4 is 16384x16384 pixels, which takes the file's decoded images past the 4096 MiB "
                           "allowed"),
              std::string::npos)
        << message;
}

TEST(ImageErrors, AHeaderClaimingMoreThanItsBytesCanHoldIsRefused) {
    // 4096 x 4096 RGBA: 64 MiB of filtered rows, which deflate cannot make of 64 bytes.
    TempDir dir;
    expectTextError(dir, withImages({embedded(pngClaimingSize(4096, 4096))}).json(),
                    "image 0 claims 4096x4096 pixels, more than its");
}

TEST(ImageErrors, MaxImageDimensionOption) {
    TempDir dir;
    engine::LoadOptions options;
    options.maxImageDimension = 2;
    const std::string json = withImages({embedded(encodePng(4, 1, 1, {1, 2, 3, 4}))}).json();
    expectTextError(dir, json, "image 0 is 4x1 pixels, more than the 2 allowed per side", options);
    options.maxImageDimension = 4;
    EXPECT_EQ(loadText(dir, json, "scene.gltf", options).images.size(), 1u);
}

TEST(ImageErrors, FormatsOtherThanPngAndJpeg) {
    TempDir dir;
    GltfBuilder g;
    g.images = {inBufferView(g, {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0}, "image/gif")};
    g.textures = {R"({"source":0})"};
    expectTextError(dir, g.json(), "image 0 is not a PNG, JPEG or WebP image");
}

TEST(ImageErrors, ImageBufferViewPastItsBuffer) {
    TempDir dir;
    GltfBuilder g;
    g.images = {inBufferView(g, kRedGreen, "image/png")};
    g.bufferViews[0] = R"({"buffer":0,"byteOffset":16,"byteLength":100000})";
    g.textures = {R"({"source":0})"};
    expectTextError(dir, g.json(), "extends past the end of buffer 0");
}
