#pragma once
// Opening a scene for the viewer: upload, choose its probes, warm its
// materials, as render does (tools/common/scene_opening.h). Either all of
// that succeeds or the error (engine::Error, one line) leaves the scene shown
// before untouched.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "reflect/passes/live_scene.h"
#include "reflect/scene/probe_sites.h"
#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"

namespace engine {
class Context;
class Renderer;
}  // namespace engine

namespace viewer {

struct LoadedScene {
    std::filesystem::path path;
    std::unique_ptr<engine::LiveScene> live;
    size_t triangles = 0;  // drawn per frame, over all instances
    bool animated = false;
    int animation = -1;  // the one that plays, or engine::kAllAnimations
    std::vector<engine::Node> restNodes;  // as loaded, to start another animation from
};

// Whether a dropped file looks like something to open (.gltf or .glb).
bool isGltfPath(const std::filesystem::path& path);

// The probe options for a scene dropped on the window: the command line's
// size and position, but not its --probe/--no-probe, whose node names are
// the first scene's (another scene lacking them is no reason to refuse it).
engine::ProbeOptions probesForDroppedScene(const engine::ProbeOptions& commandLine);
// The GPU half of opening (the CPU half is cli::readScene). The device must
// be idle: warming up waits for it.
// Warms FXAA for targets of `size` too, whether it is on or not: X turns it
// on at any time; and, where `upscale`, dynamic resolution's upscale, and
// gives the scene levels of detail (engine::addLevelsOfDetail) for it.
LoadedScene uploadScene(const engine::Context& context, engine::Renderer& renderer, engine::Scene scene,
                        const std::filesystem::path& path, const engine::GpuSceneOptions& upload,
                        const engine::ProbeOptions& probes, const engine::RenderSettings& settings, glm::uvec2 size,
                        bool upscale);

}  // namespace viewer
