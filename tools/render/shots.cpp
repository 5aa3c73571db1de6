#include "shots.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/output_pattern.h"
#include "common/scene_opening.h"
#include "common/scene_view.h"

std::vector<std::filesystem::path> inputScenes(const RenderOptions& options) {
    std::vector<std::filesystem::path> scenes{cli::scenePath(options.scene)};
    scenes.insert(scenes.end(), options.moreScenes.begin(), options.moreScenes.end());
    return scenes;
}

ShotCamera requestedCamera(const RenderOptions& options) {
    if (options.scene.camera) return {"camera" + std::to_string(*options.scene.camera), options.scene.camera};
    return {options.scene.explicitCamera ? "view" : "default", std::nullopt};
}

std::vector<ShotCamera> sceneCameras(const RenderOptions& options, const engine::Scene& scene) {
    if (!options.allCameras || scene.cameraInstances.empty()) return {requestedCamera(options)};
    std::vector<ShotCamera> cameras;
    for (size_t i = 0; i < scene.cameraInstances.size(); ++i) cameras.push_back({"camera" + std::to_string(i), int(i)});
    return cameras;
}

engine::View shotView(const RenderOptions& options, const ShotCamera& camera, const engine::Scene& scene,
                      const engine::Bounds& restBounds, uint32_t frame) {
    const float aspect = float(options.scene.width) / float(options.scene.height);
    if (options.turntable == 0) {
        cli::SceneOptions chosen = options.scene;
        chosen.camera = camera.sceneCamera;
        return cli::chooseView(chosen, scene, aspect);
    }
    // Whole turns are taken out in integers, so that frame n and frame n + N
    // are the same view exactly.
    const float angle = float(2.0 * M_PI * double(frame % options.turntable) / double(options.turntable));
    if (const std::optional<cli::ExplicitCamera>& c = options.scene.explicitCamera) {
        const glm::vec3 eye =
            c->target + glm::mat3(glm::rotate(glm::mat4(1.0f), angle, glm::normalize(c->up))) * (c->eye - c->target);
        cli::SceneOptions turned = options.scene;
        turned.explicitCamera->eye = eye;
        return cli::chooseView(turned, scene, aspect);
    }
    return engine::viewOrbitingBounds(restBounds, cli::kFramingFovRadians, aspect, angle);
}

std::filesystem::path shotPath(const std::string& pattern, const std::filesystem::path& scenePath,
                               const ShotCamera& camera, uint32_t frame) {
    return cli::expandOutputPattern(pattern, {frame, scenePath.stem().string(), camera.name});
}
