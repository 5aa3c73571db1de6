#include "test_support.h"

#include <atomic>
#include <cmath>
#include <cstdlib>

#include "reflect/environment/environment_map.h"
#include "reflect/output/headless.h"
#include "reflect/output/readback.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/upload/gpu_scene.h"
#include "reflect/vulkan/commands.h"
#include "validation.h"

namespace test {
namespace {

// Before any Vulkan call: lavapipe only, and Mesa's shader cache in the build tree.
const bool kEnvironmentReady = [] {
    const char* lavapipe = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";
    if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES")) {
        setenv("VK_DRIVER_FILES", lavapipe, 1);
        setenv("VK_ICD_FILENAMES", lavapipe, 1);  // older loaders read this name
    }
    setenv("MESA_SHADER_CACHE_DIR", REFLECT_MESA_SHADER_CACHE, 0);
    return true;
}();

}  // namespace

std::string envOr(const char* name, const std::string& fallback) {
    const char* value = std::getenv(name);
    return value && *value ? value : fallback;
}

std::filesystem::path sourceDir() { return envOr("REFLECT_SOURCE_DIR", REFLECT_SOURCE_DIR); }

std::filesystem::path sharedAssetsDir() {
    return envOr("REFLECT_SHARED_ASSETS", (sourceDir() / ".." / "shared" / "assets").string());
}

std::filesystem::path outputDir(const std::string& name) {
    std::filesystem::path dir =
        std::filesystem::path(envOr("REFLECT_TEST_OUTPUT", REFLECT_TEST_OUTPUT)) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

FrameRenderer::FrameRenderer(const engine::Scene& scene, const RenderRequest& request)
    : context_(sharedContext()), request_(request) {
    const VkSampleCountFlagBits samples = engine::supportedSampleCount(context_, request.samples);
    renderer_ = std::make_unique<engine::Renderer>(context_, samples);
    if (request.panorama) renderer_->setPanorama(engine::radianceFromSrgb(*request.panorama));
    engine::GpuScene gpuScene(context_, scene, request.upload);
    scene_ = request.probes ? std::make_unique<engine::LiveScene>(context_, std::move(gpuScene), *request.probes)
                            : std::make_unique<engine::LiveScene>(context_, std::move(gpuScene));
    renderer_->warmUp(*scene_, request.settings, {request.post, request.width, request.height, request.supersampling});
    target_ = std::make_unique<engine::RenderTarget>(context_, request.width, request.height, samples, request.post,
                                                     request.supersampling);
}

FrameRenderer::~FrameRenderer() {
    // The members go only once the GPU is done with them.
    vkDeviceWaitIdle(context_.device());
}

engine::Pixels FrameRenderer::frame(const engine::View& view, uint32_t slot) {
    if (slot == 0) return engine::renderToPixels(context_, *renderer_, *scene_, *target_, view, request_.settings);
    engine::Readback readback(context_, target_->width(), target_->height());
    engine::OneShotCommands commands(context_);
    commands.run([&](VkCommandBuffer cmd) {
        renderer_->record(cmd, slot, *target_, *scene_, view, request_.settings);
        readback.record(cmd, target_->color().handle());
    });
    return readback.pixels();
}

engine::Pixels render(const engine::Scene& scene, const engine::View& view, const RenderRequest& request) {
    return FrameRenderer(scene, request).frame(view);
}

float srgbToLinear(float byteValue) {
    float c = byteValue / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 pixelBytes(const engine::Pixels& p, uint32_t x, uint32_t y) {
    const uint8_t* px = p.at(x, y);
    return {float(px[0]), float(px[1]), float(px[2])};
}

glm::vec3 pixelLinear(const engine::Pixels& p, uint32_t x, uint32_t y) {
    glm::vec3 b = pixelBytes(p, x, y);
    return {srgbToLinear(b.x), srgbToLinear(b.y), srgbToLinear(b.z)};
}

}  // namespace test
