#include "loader_test_support.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <fstream>
#include <random>

namespace loader_test {

namespace {

void putBigEndian32(std::vector<uint8_t>& out, uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

void putLittleEndian32(std::vector<uint8_t>& out, uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

uint32_t crc32(const uint8_t* data, size_t size) {
    static const std::array<uint32_t, 256> table = [] {
        std::array<uint32_t, 256> t{};
        for (uint32_t n = 0; n < 256; ++n) {
            uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

void putPngChunk(std::vector<uint8_t>& png, const char type[4], const std::vector<uint8_t>& data) {
    putBigEndian32(png, static_cast<uint32_t>(data.size()));
    std::vector<uint8_t> typed(type, type + 4);
    typed.insert(typed.end(), data.begin(), data.end());
    png.insert(png.end(), typed.begin(), typed.end());
    putBigEndian32(png, crc32(typed.data(), typed.size()));
}

std::vector<uint8_t> pngStart(uint32_t width, uint32_t height, int channels) {
    static constexpr uint8_t kColorType[] = {0, 0, 4, 2, 6};  // by channel count
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    std::vector<uint8_t> ihdr;
    putBigEndian32(ihdr, width);
    putBigEndian32(ihdr, height);
    ihdr.insert(ihdr.end(), {8, kColorType[channels], 0, 0, 0});
    putPngChunk(png, "IHDR", ihdr);
    return png;
}

// A zlib stream of stored (uncompressed) deflate blocks.
std::vector<uint8_t> zlibStored(const std::vector<uint8_t>& raw) {
    std::vector<uint8_t> out = {0x78, 0x01};
    size_t pos = 0;
    do {
        const size_t n = std::min<size_t>(raw.size() - pos, 65535);
        const bool last = pos + n == raw.size();
        out.push_back(last ? 1 : 0);
        out.push_back(static_cast<uint8_t>(n));
        out.push_back(static_cast<uint8_t>(n >> 8));
        out.push_back(static_cast<uint8_t>(~n));
        out.push_back(static_cast<uint8_t>(~n >> 8));
        out.insert(out.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
                   raw.begin() + static_cast<std::ptrdiff_t>(pos + n));
        pos += n;
    } while (pos < raw.size());
    uint32_t a = 1, b = 0;
    for (uint8_t byte : raw) {
        a = (a + byte) % 65521;
        b = (b + a) % 65521;
    }
    putBigEndian32(out, (b << 16) | a);
    return out;
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
    return out;
}

}  // namespace

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() / ("reflect-loader-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(counter++) + "-" + std::to_string(random()));
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
    return write(name, std::vector<uint8_t>(text.begin(), text.end()));
}

std::filesystem::path TempDir::write(const std::string& name, const std::vector<uint8_t>& bytes) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return file;
}

size_t BufferBuilder::appendBytes(const void* data, size_t size, size_t alignment) {
    while (bytes_.size() % std::max<size_t>(alignment, 4) != 0) bytes_.push_back(0);
    const size_t offset = bytes_.size();
    const auto* first = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), first, first + size);
    return offset;
}

std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, int channels, const std::vector<uint8_t>& pixels) {
    std::vector<uint8_t> png = pngStart(width, height, channels);
    std::vector<uint8_t> raw;
    const size_t rowBytes = size_t{width} * static_cast<size_t>(channels);
    for (uint32_t y = 0; y < height; ++y) {
        raw.push_back(0);  // filter: none
        const auto row = pixels.begin() + static_cast<std::ptrdiff_t>(y * rowBytes);
        raw.insert(raw.end(), row, row + static_cast<std::ptrdiff_t>(rowBytes));
    }
    putPngChunk(png, "IDAT", zlibStored(raw));
    putPngChunk(png, "IEND", {});
    return png;
}

std::vector<uint8_t> pngClaimingSize(uint32_t width, uint32_t height) {
    std::vector<uint8_t> png = pngStart(width, height, 4);
    putPngChunk(png, "IDAT", zlibStored(std::vector<uint8_t>(64, 0)));
    putPngChunk(png, "IEND", {});
    return png;
}

std::vector<uint8_t> encodeGlb(const std::string& json, const std::vector<uint8_t>& bin) {
    std::string paddedJson = json;
    while (paddedJson.size() % 4 != 0) paddedJson += ' ';
    std::vector<uint8_t> paddedBin = bin;
    while (paddedBin.size() % 4 != 0) paddedBin.push_back(0);
    const size_t total = 12 + 8 + paddedJson.size() + (bin.empty() ? 0 : 8 + paddedBin.size());
    std::vector<uint8_t> glb = {'g', 'l', 'T', 'F'};
    putLittleEndian32(glb, 2);
    putLittleEndian32(glb, static_cast<uint32_t>(total));
    putLittleEndian32(glb, static_cast<uint32_t>(paddedJson.size()));
    putLittleEndian32(glb, 0x4e4f534a);  // "JSON"
    glb.insert(glb.end(), paddedJson.begin(), paddedJson.end());
    if (!bin.empty()) {
        putLittleEndian32(glb, static_cast<uint32_t>(paddedBin.size()));
        putLittleEndian32(glb, 0x004e4942);  // "BIN\0"
        glb.insert(glb.end(), paddedBin.begin(), paddedBin.end());
    }
    return glb;
}

int GltfBuilder::addView(size_t byteOffset, size_t byteLength, size_t byteStride) {
    std::string view =
        R"({"buffer":0,"byteOffset":)" + std::to_string(byteOffset) + R"(,"byteLength":)" + std::to_string(byteLength);
    if (byteStride != 0) view += R"(,"byteStride":)" + std::to_string(byteStride);
    bufferViews.push_back(view + "}");
    return static_cast<int>(bufferViews.size()) - 1;
}

int GltfBuilder::addAccessorJson(int view, int componentType, size_t count, const std::string& type, bool normalized,
                                 const std::string& extra) {
    std::string accessor = "{";
    if (view >= 0) accessor += R"("bufferView":)" + std::to_string(view) + ",";
    accessor += R"("componentType":)" + std::to_string(componentType) + R"(,"count":)" + std::to_string(count) +
                R"(,"type":")" + type + "\"";
    if (normalized) accessor += R"(,"normalized":true)";
    if (!extra.empty()) accessor += "," + extra;
    accessors.push_back(accessor + "}");
    return static_cast<int>(accessors.size()) - 1;
}

int GltfBuilder::addMesh(const std::string& attributes, const std::string& extra) {
    std::string primitive = R"({"attributes":{)" + attributes + "}";
    if (!extra.empty()) primitive += "," + extra;
    meshes.push_back(R"({"primitives":[)" + primitive + "}]}");
    return static_cast<int>(meshes.size()) - 1;
}

size_t GltfBuilder::components(const std::string& type) {
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    return 1;
}

std::string GltfBuilder::json() const {
    const std::string uri = dataUri(bin.bytes());
    return document(&uri);
}

std::string GltfBuilder::json(const std::string& bufferUri) const { return document(&bufferUri); }

std::string GltfBuilder::glbJson() const { return document(nullptr); }

std::string GltfBuilder::document(const std::string* bufferUri) const {
    std::string out = R"({"asset":{"version":"2.0"})";
    if (!bin.bytes().empty()) {
        out += R"(,"buffers":[{"byteLength":)" + std::to_string(bin.bytes().size());
        if (bufferUri) out += R"(,"uri":")" + *bufferUri + "\"";
        out += "}]";
    }
    const std::pair<const char*, const std::vector<std::string>*> arrays[] = {
        {"bufferViews", &bufferViews}, {"accessors", &accessors}, {"meshes", &meshes},     {"materials", &materials},
        {"textures", &textures},       {"images", &images},       {"samplers", &samplers}, {"nodes", &nodes},
        {"scenes", &scenes},           {"cameras", &cameras}};
    for (const auto& [name, items] : arrays)
        if (!items->empty()) out += ",\"" + std::string(name) + "\":[" + join(*items) + "]";
    if (!extraMembers.empty()) out += "," + extraMembers;
    return out + "}";
}

engine::Scene loadText(const TempDir& dir, const std::string& json, const std::string& name,
                       const engine::LoadOptions& options) {
    return engine::loadScene(dir.write(name, json), options);
}

std::string loadError(const std::filesystem::path& path, const engine::LoadOptions& options) {
    try {
        engine::loadScene(path, options);
    } catch (const engine::Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
        EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << "does not name the file first: " << message;
        return message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an engine::Error: " << e.what();
        return {};
    }
    ADD_FAILURE() << "loading " << path << " did not fail";
    return {};
}

std::string loadTextError(const TempDir& dir, const std::string& json, const engine::LoadOptions& options) {
    return loadError(dir.write("scene.gltf", json), options);
}

void expectTextError(const TempDir& dir, const std::string& json, const std::string& expected,
                     const engine::LoadOptions& options) {
    const std::string message = loadTextError(dir, json, options);
    EXPECT_NE(message.find(expected), std::string::npos) << "expected \"" << expected << "\" in: " << message;
}

}  // namespace loader_test
