#pragma once
// What the render and CLI tests share: paths from the build, a validated
// Vulkan context on lavapipe, scenes written from JSON, pixel helpers.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "engine/camera.h"
#include "engine/context.h"
#include "engine/image_io.h"
#include "engine/render_settings.h"
#include "engine/scene.h"

namespace test {

std::filesystem::path sourceDir();
std::filesystem::path sharedAssetsDir();  // may not exist
// A fresh, empty directory for one test's files under the build's test-output.
std::filesystem::path outputDir(const std::string& name);
std::string envOr(const char* name, const std::string& fallback);

// A context with core and synchronisation validation; tests assert that its
// message count stays zero.
std::unique_ptr<engine::Context> makeValidatedContext();

struct RenderRequest {
    uint32_t width = 64;
    uint32_t height = 64;
    uint32_t samples = 1;  // analytic tests read pixel centres without resolve blur
    engine::RenderSettings settings;
    std::optional<engine::Image> panorama;  // the environment instead of the sky gradient
};

// Renders a scene with a view, on a shared validated context; fails the test
// on any validation message.
engine::Pixels render(const engine::Scene& scene, const engine::View& view, const RenderRequest& request);

// Writes `json` as name.gltf in dir (with any extra files the caller wrote
// there) and returns its path.
std::filesystem::path writeGltf(const std::filesystem::path& dir, const std::string& name, const std::string& json);
std::string base64(const void* data, size_t size);

glm::vec3 pixelLinear(const engine::Pixels& p, uint32_t x, uint32_t y);  // sRGB bytes decoded to linear
glm::vec3 pixelBytes(const engine::Pixels& p, uint32_t x, uint32_t y);   // raw 0..255
float srgbToLinear(float byteValue);

}  // namespace test
