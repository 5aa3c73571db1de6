#pragma once
// Builds small glTF files for the loader tests: binary buffers, data URIs,
// PNG and GLB encoders, and a temporary folder per test.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/scene.h"
#include "engine/scene_loader.h"
#include "gltf_writer.h"

namespace loader_test {

// glTF enums, spelled out so the tests read like the spec.
constexpr int kByte = 5120;
constexpr int kUnsignedByte = 5121;
constexpr int kShort = 5122;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;

// A fresh folder under the system temp folder, removed with its contents.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path write(const std::string& name, const std::string& text) const;
    std::filesystem::path write(const std::string& name, const std::vector<uint8_t>& bytes) const;

private:
    std::filesystem::path path_;
};

using gltf::dataUri;

// Little-endian binary data, each append aligned to its element size.
class BufferBuilder {
public:
    template <typename T>
    size_t append(const std::vector<T>& values) {
        return appendBytes(values.data(), values.size() * sizeof(T), sizeof(T));
    }
    size_t appendBytes(const void* data, size_t size, size_t alignment);
    const std::vector<uint8_t>& bytes() const { return bytes_; }

private:
    std::vector<uint8_t> bytes_;
};

// 8-bit PNG (stored, uncompressed deflate) of `channels` 1 (grey), 2 (grey +
// alpha), 3 (RGB) or 4 (RGBA); pixels row by row, top first.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, int channels, const std::vector<uint8_t>& pixels);
// A well-formed PNG header claiming width x height, followed by the pixel
// data of a far smaller image.
std::vector<uint8_t> pngClaimingSize(uint32_t width, uint32_t height);

// A GLB with the JSON chunk and, when `bin` is not empty, a BIN chunk.
std::vector<uint8_t> encodeGlb(const std::string& json, const std::vector<uint8_t>& bin);

// A glTF document assembled from JSON fragments; the arrays are written only
// when not empty. Buffer 0 holds `bin`.
struct GltfBuilder {
    BufferBuilder bin;
    std::vector<std::string> bufferViews, accessors, meshes, materials, textures, images, samplers, nodes, scenes,
        cameras;
    std::string extraMembers;  // more top-level members, e.g. R"("scene": 0)", without a trailing comma

    int addView(size_t byteOffset, size_t byteLength, size_t byteStride = 0);
    // Appends `values` to the buffer with a bufferView and an accessor of
    // `type` ("SCALAR", "VEC3", ...) and `componentType`; returns the accessor.
    template <typename T>
    int addAccessor(const std::vector<T>& values, const std::string& type, int componentType, bool normalized = false) {
        const size_t offset = bin.append(values);
        const int view = addView(offset, values.size() * sizeof(T));
        return addAccessorJson(view, componentType, values.size() / components(type), type, normalized);
    }
    int addAccessorJson(int view, int componentType, size_t count, const std::string& type, bool normalized = false,
                        const std::string& extra = "");
    int addPositions(const std::vector<float>& xyz) { return addAccessor(xyz, "VEC3", kFloat); }
    // A mesh of one primitive with `attributes` (JSON object body) and more
    // primitive members in `extra`; returns the mesh index.
    int addMesh(const std::string& attributes, const std::string& extra = "");

    static size_t components(const std::string& type);

    // The document with buffer 0 as a data URI, or with `bufferUri` as given
    // (e.g. an external file name), or for GLB with no URI at all.
    std::string json() const;
    std::string json(const std::string& bufferUri) const;
    std::string glbJson() const;

private:
    std::string document(const std::string* bufferUri) const;
};

// Writes `json` as name in dir and loads it.
engine::Scene loadText(const TempDir& dir, const std::string& json, const std::string& name = "scene.gltf",
                       const engine::LoadOptions& options = {});

// The message of the engine::Error that loading `path` throws; a test
// failure when it throws nothing or something else.
std::string loadError(const std::filesystem::path& path, const engine::LoadOptions& options = {});
std::string loadTextError(const TempDir& dir, const std::string& json, const engine::LoadOptions& options = {});
// Loading `json` fails with a message containing `expected`.
void expectTextError(const TempDir& dir, const std::string& json, const std::string& expected,
                     const engine::LoadOptions& options = {});

// A unit right triangle in the z = 0 plane (counter-clockwise seen from +Z).
inline const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

}  // namespace loader_test
