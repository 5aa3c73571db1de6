// render_png SCENE.gltf OUT.png: the engine's whole path, as a library user
// calls it. Probes and the static environment take their defaults.
#include <cstdio>
#include <exception>

#include "reflect/image/image_io.h"
#include "reflect/load/scene_loader.h"
#include "reflect/output/headless.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/camera.h"
#include "reflect/upload/gpu_scene.h"
#include "reflect/vulkan/context.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: render_png SCENE.gltf OUT.png\n");
        return 2;
    }
    try {
        const uint32_t width = 640, height = 360;
        engine::Context context;  // the best device: a GPU, else lavapipe
        const VkSampleCountFlagBits samples = engine::supportedSampleCount(context, 4);
        engine::Renderer renderer(context, samples);
        engine::RenderTarget target(context, width, height, samples);

        engine::Scene scene = engine::loadScene(argv[1]);
        const float aspect = float(width) / float(height);
        const engine::View view = scene.cameraInstances.empty()
                                      ? engine::viewFramingBounds(scene.bounds, 0.785f, aspect)
                                      : engine::viewFromSceneCamera(scene, scene.cameraInstances.front(), aspect);
        // A probe for each mirror-like object.
        engine::LiveScene liveScene(context, engine::GpuScene(context, std::move(scene)), engine::ProbeOptions{});

        const engine::Pixels pixels = engine::renderToPixels(context, renderer, liveScene, target, view, {});
        engine::writeImage(argv[2], pixels);
        std::printf("%s: %ux%u on %s\n", argv[2], pixels.width, pixels.height, context.deviceName().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "render_png: %s\n", e.what());
        return 1;
    }
}
