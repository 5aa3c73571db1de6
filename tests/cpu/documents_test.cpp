// Whole files: .gltf with external or embedded buffers, .glb, broken JSON,
// broken GLB chunks, missing files, required extensions.

#include "loader_test_support.h"

using namespace loader_test;

namespace {

GltfBuilder triangleModel() {
    GltfBuilder g;
    g.addPositions(kTriangle);
    g.addMesh(R"("POSITION":0)");
    g.nodes.push_back(R"({"mesh":0})");
    return g;
}

void putLittleEndian32(std::vector<uint8_t>& bytes, size_t offset, uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes[offset + static_cast<size_t>(i)] = static_cast<uint8_t>(value >> (8 * i));
}

void expectFileError(const std::filesystem::path& path, const std::string& expected) {
    const std::string message = loadError(path);
    EXPECT_NE(message.find(expected), std::string::npos) << "expected \"" << expected << "\" in: " << message;
}

// The triangle document with its asset object replaced.
std::string withAsset(const std::string& asset) {
    std::string json = triangleModel().json();
    const std::string original = R"("asset":{"version":"2.0"})";
    const size_t at = json.find(original);
    EXPECT_NE(at, std::string::npos) << json;
    return at == std::string::npos ? json : json.replace(at, original.size(), R"("asset":)" + asset);
}

}  // namespace

TEST(Documents, ExternalBufferFile) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    dir.write("triangle.bin", g.bin.bytes());
    const engine::Scene scene = loadText(dir, g.json("triangle.bin"));
    EXPECT_EQ(scene.vertices.size(), 3u);
    EXPECT_EQ(scene.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(Documents, GlbWithBinChunk) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    const engine::Scene scene = engine::loadScene(dir.write("triangle.glb", encodeGlb(g.glbJson(), g.bin.bytes())));
    ASSERT_EQ(scene.vertices.size(), 3u);
    EXPECT_EQ(scene.vertices[2].position, glm::vec3(0, 1, 0));
    ASSERT_EQ(scene.meshInstances.size(), 1u);
}

// Readers must ignore chunks of unknown types: after the BIN chunk, or in
// its place in a GLB without one.
TEST(Documents, UnknownGlbChunksAreIgnored) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    const std::vector<uint8_t> extra = {8, 0, 0, 0, 'X', 'T', 'R', 'A', 1, 2, 3, 4, 5, 6, 7, 8};
    const auto withExtra = [&](std::vector<uint8_t> glb) {
        glb.insert(glb.end(), extra.begin(), extra.end());
        const auto total = static_cast<uint32_t>(glb.size());
        std::memcpy(glb.data() + 8, &total, 4);
        return glb;
    };
    EXPECT_EQ(engine::loadScene(dir.write("after.glb", withExtra(encodeGlb(g.glbJson(), g.bin.bytes()))))
                  .vertices.size(),
              3u);
    // No BIN chunk: the buffer is a data URI, and the unknown chunk comes second.
    EXPECT_EQ(engine::loadScene(dir.write("instead.glb", withExtra(encodeGlb(g.json(), {})))).vertices.size(), 3u);
}

TEST(Documents, GlbIsRecognisedByItsMagic) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    EXPECT_EQ(engine::loadScene(dir.write("named.gltf", encodeGlb(g.glbJson(), g.bin.bytes()))).vertices.size(), 3u);
}

TEST(Documents, UnknownExtensionsUsedAreOnlyWarnedAbout) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.extraMembers = R"("extensionsUsed":["KHR_texture_transform","EXT_fancy"],
                        "extensionsRequired":["KHR_texture_transform","KHR_lights_punctual"])";
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("uses extension 'EXT_fancy', which is ignored"), std::string::npos);
}

TEST(DocumentErrors, UnsupportedRequiredExtension) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    // Debian packages no KTX2 reader.
    g.extraMembers = R"("extensionsUsed":["KHR_texture_basisu"],
                        "extensionsRequired":["KHR_texture_basisu"])";
    expectTextError(dir, g.json(), "requires unsupported extension 'KHR_texture_basisu'");
}

TEST(DocumentErrors, TruncatedJson) {
    TempDir dir;
    const std::string json = triangleModel().json();
    expectTextError(dir, json.substr(0, json.size() / 2), "invalid glTF: ");
    expectTextError(dir, json.substr(0, json.size() / 2), "parse error");
}

TEST(DocumentErrors, NotJsonAtAll) {
    TempDir dir;
    expectTextError(dir, "", "invalid glTF: JSON string too short");
    expectTextError(dir, "[1, 2, 3]", "Root element is not a JSON object");
}

TEST(DocumentErrors, DeeplyNestedJsonIsRejectedBeforeParsing) {
    TempDir dir;
    // tinygltf would recurse once per level and overflow the stack.
    const std::string json =
        R"({"asset":{"version":"2.0"},"extras":)" + std::string(100000, '[') + std::string(100000, ']') + "}";
    expectTextError(dir, json, "JSON nesting is deeper than 128 levels");
}

TEST(Documents, LaterMinorVersionsAndAMinVersionOfTwoPointZeroLoad) {
    TempDir dir;
    EXPECT_EQ(loadText(dir, withAsset(R"({"version":"2.1"})")).vertices.size(), 3u);
    EXPECT_EQ(loadText(dir, withAsset(R"({"version":"2.0","minVersion":"2.0"})")).vertices.size(), 3u);
}

TEST(DocumentErrors, OtherVersionsAreRefusedSayingWhich) {
    TempDir dir;
    expectTextError(dir, withAsset(R"({"version":"1.0"})"),
                    "is glTF 1.0, which is not supported: convert it to glTF 2.0");
    expectTextError(dir, withAsset(R"({"version":"3.0"})"), "is glTF 3.0, which is not supported (only glTF 2.x is)");
    expectTextError(dir, withAsset(R"({"version":"2.1","minVersion":"2.1"})"),
                    "needs glTF 2.1 (asset.minVersion), and only glTF 2.0 is supported");
    expectTextError(dir, withAsset(R"({"version":"2.0","minVersion":"3.0"})"), "needs glTF 3.0 (asset.minVersion)");
    for (const char* version : {"2", "2.", ".0", "two", "2.0.1", "-2.0", ""})
        expectTextError(dir, withAsset(R"({"version":")" + std::string(version) + R"("})"), "is not a glTF version");
    expectTextError(dir, withAsset(R"({"version":"2.0","minVersion":"2.x"})"),
                    "asset.minVersion '2.x' is not a glTF version");
}

TEST(DocumentErrors, GlbContainersOtherThanVersionTwoAreRefused) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    std::vector<uint8_t> glb = encodeGlb(g.glbJson(), g.bin.bytes());
    putLittleEndian32(glb, 4, 1);
    expectFileError(dir.write("old.glb", glb), "is a glTF 1.0 binary, which is not supported: convert it to glTF 2.0");
    putLittleEndian32(glb, 4, 3);
    expectFileError(dir.write("later.glb", glb), "is a GLB of container version 3, which is not supported (only 2 is)");
}

TEST(DocumentErrors, MissingFiles) {
    TempDir dir;
    expectFileError(dir.path() / "nothing.gltf", "cannot read file: no such file");
    expectFileError(dir.path(), "cannot read file: not a regular file");
    const GltfBuilder g = triangleModel();
    expectTextError(dir, g.json("missing.bin"), "missing.bin");
}

TEST(DocumentErrors, BufferShorterThanItsByteLength) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    std::vector<uint8_t> shortBin = g.bin.bytes();
    shortBin.resize(20);
    dir.write("short.bin", shortBin);
    expectTextError(dir, g.json("short.bin"), "File size mismatch");
}

TEST(DocumentErrors, DataUriOfTheWrongLengthGivesAShortMessage) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.bin.append(std::vector<uint8_t>(100000, 7));
    std::string json = g.json();
    const std::string length = R"("byteLength":)" + std::to_string(g.bin.bytes().size());
    // Data shorter than byteLength (longer is allowed).
    json.replace(json.find(length), length.size(), R"("byteLength":)" + std::to_string(g.bin.bytes().size() + 40));
    const std::string message = loadTextError(dir, json);
    EXPECT_NE(message.find("Failed to decode 'uri' : data:application/octet-stream;base64,AAAAAAAA..."),
              std::string::npos)
        << message;
    EXPECT_LT(message.size(), 600u);
}

TEST(DocumentErrors, BadGlbChunks) {
    TempDir dir;
    const GltfBuilder g = triangleModel();
    const std::vector<uint8_t> good = encodeGlb(g.glbJson(), g.bin.bytes());
    const size_t binHeader = 20 + (g.glbJson().size() + 3) / 4 * 4;

    std::vector<uint8_t> badMagic = good;
    badMagic[0] = 'x';
    expectFileError(dir.write("magic.glb", badMagic), "invalid GLB: Invalid magic");

    std::vector<uint8_t> jsonType = good;
    putLittleEndian32(jsonType, 16, 0x12345678);
    expectFileError(dir.write("json-type.glb", jsonType), "invalid GLB: ");

    std::vector<uint8_t> jsonLength = good;
    putLittleEndian32(jsonLength, 12, 0x7ffffff0);
    expectFileError(dir.write("json-length.glb", jsonLength), "invalid GLB: ");

    // A second chunk of another type is no BIN chunk (and is ignored): the
    // buffer that needs one has no data.
    std::vector<uint8_t> binType = good;
    putLittleEndian32(binType, binHeader + 4, 0x12345678);
    expectFileError(dir.write("bin-type.glb", binType), "GLB with empty BIN chunk");

    std::vector<uint8_t> binLength = good;
    putLittleEndian32(binLength, binHeader, 4000);
    expectFileError(dir.write("bin-length.glb", binLength), "invalid GLB: its BIN chunk ends at byte");

    // A BIN chunk whose length leaves no room for its own 8-byte header: the
    // file ends 8 bytes before the chunk does (tinygltf 2.7 does not count
    // the header, and read past the file's end for a buffer of that length).
    std::string json = g.glbJson();
    const std::string length = "\"byteLength\":" + std::to_string(g.bin.bytes().size());
    ASSERT_NE(json.find(length), std::string::npos) << json;
    json.replace(json.find(length), length.size(), "\"byteLength\":" + std::to_string(g.bin.bytes().size() + 8));
    std::vector<uint8_t> binPastTheEnd = encodeGlb(json, g.bin.bytes());
    const size_t binChunk = 20 + (json.size() + 3) / 4 * 4;
    putLittleEndian32(binPastTheEnd, binChunk, static_cast<uint32_t>(binPastTheEnd.size() - binChunk));
    expectFileError(dir.write("bin-past-the-end.glb", binPastTheEnd), "invalid GLB: its BIN chunk");

    std::vector<uint8_t> totalLength = good;
    putLittleEndian32(totalLength, 8, static_cast<uint32_t>(good.size() + 100));
    expectFileError(dir.write("total-length.glb", totalLength), "invalid GLB: ");

    std::vector<uint8_t> truncated = good;
    truncated.resize(good.size() - 8);
    expectFileError(dir.write("truncated.glb", truncated), "invalid GLB: ");

    expectFileError(dir.write("tiny.glb", std::vector<uint8_t>{'g', 'l', 'T', 'F', 2, 0}), "invalid GLB: ");

    expectFileError(dir.write("no-bin.glb", encodeGlb(g.glbJson(), {})), "invalid GLB: ");
}

// glTF allows a buffer without a uri in a .gltf (tinygltf 2.7 does not):
// while nothing reads it, the file loads; a read of it is refused.
TEST(Documents, ABufferWithoutUriLoadsWhileNothingReadsIt) {
    TempDir dir;
    GltfBuilder g;
    g.addMesh(R"("POSITION":)" + std::to_string(g.addPositions(kTriangle)));
    g.nodes = {R"({"mesh":0})"};
    std::string json = g.json();
    const size_t buffers = json.find(R"("buffers":[)") + 11;
    json.insert(buffers, R"({"byteLength":64},)");  // buffer 0 now: nothing points at it
    json.replace(json.find(R"("buffer":0)"), 10, R"("buffer":1)");
    const engine::Scene scene = loadText(dir, json);
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].primitives.size(), 1u);
    EXPECT_TRUE(hasWarning(scene, "buffer 0 has no uri"));

    std::string reads = json;
    reads.replace(reads.find(R"("buffer":1)"), 10, R"("buffer":0)");
    expectTextError(dir, reads, "extends past the end of buffer 0 (0 bytes)");
}

// A file that requires an extension tinygltf cannot even read (a compressed
// primitive's index accessor without a bufferView, of an extension this
// loader does not know) says which extension it needs.
TEST(Documents, ARequiredExtensionIsNamedEvenWhenTheParserFailsFirst) {
    TempDir dir;
    GltfBuilder g;
    const int position = g.addAccessorJson(-1, kFloat, 3, "VEC3");
    const int indices = g.addAccessorJson(-1, kUnsignedShort, 3, "SCALAR");
    g.addMesh(R"("POSITION":)" + std::to_string(position),
              R"("indices":)" + std::to_string(indices) +
                  R"(,"extensions":{"EXT_example_compression":{"bufferView":0,"attributes":{"POSITION":0}}})");
    g.bin.append(std::vector<uint32_t>{0});
    g.addView(0, 4);
    g.extraMembers = R"("extensionsUsed":["EXT_example_compression"],"extensionsRequired":["EXT_example_compression"])";
    expectTextError(dir, g.json(), "requires unsupported extension 'EXT_example_compression'");
}

// In a GLB only buffer 0 is the BIN chunk: another buffer without a uri holds
// nothing, and reading it is refused.
TEST(Documents, AGlbBufferBeyondTheFirstWithoutUriHoldsNoData) {
    TempDir dir;
    GltfBuilder g;
    g.addMesh(R"("POSITION":)" + std::to_string(g.addPositions(kTriangle)));
    g.nodes = {R"({"mesh":0})"};
    std::string json = g.glbJson();
    json.insert(json.find("]", json.find(R"("buffers":[)")), R"(,{"byteLength":36})");
    const std::filesystem::path glb = dir.write("two.glb", encodeGlb(json, g.bin.bytes()));
    const engine::Scene loaded = engine::loadScene(glb);
    EXPECT_EQ(loaded.meshes.at(0).primitives.size(), 1u);
    EXPECT_TRUE(hasWarning(loaded, "buffer 1 has no uri"));
    std::string reads = json;
    reads.replace(reads.find(R"("buffer":0)"), 10, R"("buffer":1)");
    const std::string error = loadError(dir.write("reads.glb", encodeGlb(reads, g.bin.bytes())));
    EXPECT_NE(error.find("extends past the end of buffer 1 (0 bytes)"), std::string::npos) << error;
}
