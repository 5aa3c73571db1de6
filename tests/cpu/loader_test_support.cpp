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

std::vector<uint8_t> pngClaimingSize(uint32_t width, uint32_t height, size_t dataBytes) {
    std::vector<uint8_t> png = pngStart(width, height, 4);
    putPngChunk(png, "IDAT", zlibStored(std::vector<uint8_t>(dataBytes, 0)));
    putPngChunk(png, "IEND", {});
    return png;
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

bool hasWarning(const engine::Scene& scene, const std::string& text) {
    for (const std::string& warning : scene.warnings)
        if (warning.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace loader_test
