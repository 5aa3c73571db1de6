#include "common/scene_view.h"

#include <string>

#include "reflect/base/error.h"

namespace cli {

engine::View chooseView(const SceneOptions& options, const engine::Scene& scene, float aspect) {
    if (options.explicitCamera) {
        const ExplicitCamera& c = *options.explicitCamera;
        if (glm::length(c.target - c.eye) <= 0.0f) throw engine::Error("--eye and --target are the same point");
        return engine::viewLookAt(c.eye, c.target, c.up, glm::radians(c.fovDegrees), aspect);
    }
    if (options.camera) {
        if (*options.camera >= int(scene.cameraInstances.size()))
            throw engine::Error("--camera " + std::to_string(*options.camera) + ": the scene has " +
                                std::to_string(scene.cameraInstances.size()) + " camera(s)");
        return engine::viewFromSceneCamera(scene, scene.cameraInstances[*options.camera], aspect);
    }
    if (!scene.cameraInstances.empty()) return engine::viewFromSceneCamera(scene, scene.cameraInstances[0], aspect);
    return engine::viewFramingBounds(scene.bounds, kFramingFovRadians, aspect);
}

}  // namespace cli
