#pragma once
// What one call of the render tool makes: each input scene, each camera
// asked of it, each frame; the view of each, and the file it goes to.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "options.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/scene.h"

namespace engine {
class Context;
class LiveScene;
class Renderer;
class RenderTarget;
}  // namespace engine

// What every image of the call is drawn with.
struct ShotDevice {
    const engine::Context& context;
    engine::Renderer& renderer;
    const engine::RenderTarget& target;
};

// One camera of a scene, as the output pattern's {camera} names it.
struct ShotCamera {
    std::string name;                // camera0, ... for a scene camera; view for --eye; else default
    std::optional<int> sceneCamera;  // index among the scene's cameras; none: --eye or the tool's choice
};

// A scene seen through one camera: a still, or a sequence.
struct Shot {
    const std::filesystem::path& scenePath;
    const ShotCamera& camera;
    const engine::Bounds& restBounds;  // what a turntable frames
    int animation;
};

// The scene files, in the order given (the default scene when none is).
std::vector<std::filesystem::path> inputScenes(const RenderOptions& options);

// The camera the options ask for, whatever the scene; with --camera all,
// the cameras come from each scene (sceneCameras).
ShotCamera requestedCamera(const RenderOptions& options);

// With --camera all, every camera of the scene, or the tool's own framing
// when it has none; otherwise requestedCamera.
std::vector<ShotCamera> sceneCameras(const RenderOptions& options, const engine::Scene& scene);

// The view of frame `frame` (posed as `scene` is now) through `camera`. A
// turntable orbits the framing of `restBounds` (the scene's bounds at rest,
// the same for every frame), or --eye around --target, about the up axis:
// frame n is turned 360 n / N degrees, counter-clockwise seen from above.
engine::View shotView(const RenderOptions& options, const ShotCamera& camera, const engine::Scene& scene,
                      const engine::Bounds& restBounds, uint32_t frame);

// The file a frame goes to: the output pattern, or `pattern` (the video's),
// with the scene file's name, the camera's and the frame's number.
std::filesystem::path shotPath(const std::string& pattern, const std::filesystem::path& scenePath,
                               const ShotCamera& camera, uint32_t frame = 0);
