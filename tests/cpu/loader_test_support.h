#pragma once
// What the loader tests share besides the glTF writer: PNG encoders, loading
// with its error checks, and a temporary folder per test.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gltf_writer.h"
#include "reflect/base/error.h"
#include "reflect/load/scene_loader.h"
#include "reflect/scene/scene.h"

namespace loader_test {

// The glTF writer's names (GltfBuilder, dataUri, encodeGlb, the component
// types), as the tests spell them.
using namespace gltf;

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

// 8-bit PNG (stored, uncompressed deflate) of `channels` 1 (grey), 2 (grey +
// alpha), 3 (RGB) or 4 (RGBA); pixels row by row, top first.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, int channels, const std::vector<uint8_t>& pixels);
// A well-formed PNG header claiming width x height, followed by the pixel
// data of a far smaller image: `dataBytes` of zeros.
std::vector<uint8_t> pngClaimingSize(uint32_t width, uint32_t height, size_t dataBytes = 64);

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

// Whether one of the scene's warnings contains `text`.
bool hasWarning(const engine::Scene& scene, const std::string& text);

// A unit right triangle in the z = 0 plane (counter-clockwise seen from +Z).
inline const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

}  // namespace loader_test
