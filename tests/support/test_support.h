#pragma once
// What the render and CLI tests share: paths from the build, rendering on
// the validated Vulkan context on lavapipe (validation.h), pixel helpers.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reflect/image/image_io.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/probe_sites.h"
#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"
#include "reflect/vulkan/context.h"

namespace test {

// -DREFLECT_SANITIZE=ON: AddressSanitizer's shadow memory and quarantine
// change what a program takes, and its programs need its runtime.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif

std::filesystem::path sourceDir();
std::filesystem::path sharedAssetsDir();  // may not exist
// A fresh, empty directory for one test's files under the build's test-output.
std::filesystem::path outputDir(const std::string& name);
std::string envOr(const char* name, const std::string& fallback);

struct RenderRequest {
    uint32_t width = 64;
    uint32_t height = 64;
    uint32_t samples = 1;  // analytic tests read pixel centres without resolve blur
    engine::PostFilter post = engine::PostFilter::None;
    uint32_t supersampling = 1;  // with PostFilter::Supersample
    engine::RenderSettings settings;
    std::optional<engine::Image> panorama;  // the environment instead of the sky gradient
    std::optional<engine::ProbeOptions> probes;  // live probes (none unless asked for)
    engine::GpuSceneOptions upload;
};

// One scene on the GPU with its renderer and target, on the shared validated
// context, for tests that render several frames or look into probes. Tests
// check validation themselves (validation.h).
class FrameRenderer {
public:
    FrameRenderer(const engine::Scene& scene, const RenderRequest& request);
    ~FrameRenderer();

    // Renders one frame in frame slot `slot` and reads it back; the GPU is
    // idle on return.
    engine::Pixels frame(const engine::View& view, uint32_t slot = 0);
    engine::Renderer& renderer() { return *renderer_; }
    engine::LiveScene& scene() { return *scene_; }
    engine::Context& context() { return context_; }
    RenderRequest& request() { return request_; }

private:
    engine::Context& context_;
    RenderRequest request_;
    std::unique_ptr<engine::Renderer> renderer_;
    std::unique_ptr<engine::LiveScene> scene_;
    std::unique_ptr<engine::RenderTarget> target_;
};

// Renders a scene with a view once (FrameRenderer).
engine::Pixels render(const engine::Scene& scene, const engine::View& view, const RenderRequest& request);

glm::vec3 pixelLinear(const engine::Pixels& p, uint32_t x, uint32_t y);  // sRGB bytes decoded to linear
glm::vec3 pixelBytes(const engine::Pixels& p, uint32_t x, uint32_t y);   // raw 0..255
float srgbToLinear(float byteValue);

}  // namespace test
