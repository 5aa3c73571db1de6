#include "camera_rig.h"

#include <algorithm>
#include <cmath>

#include "common/scene_view.h"

namespace viewer {

void CameraRig::reset(const engine::Scene& scene, const cli::SceneOptions* commandLine, float aspect) {
    start_ = cli::SceneOptions{};
    if (commandLine) {
        start_.camera = commandLine->camera;
        start_.explicitCamera = commandLine->explicitCamera;
    }
    mode_ = Mode::Start;
    flySpeedScale_ = 1.0f;
    cli::chooseView(start_, scene, aspect);  // a --camera the scene lacks is an error now, not at the first frame
}

engine::View CameraRig::view(const engine::Scene& scene, float aspect) const {
    switch (mode_) {
        case Mode::Start: return cli::chooseView(start_, scene, aspect);
        case Mode::SceneCamera:
            return engine::viewFromSceneCamera(scene, scene.cameraInstances[size_t(sceneCamera_)], aspect);
        case Mode::Orbit:
        case Mode::Fly: break;
    }
    return free_.view(aspect);
}

void CameraRig::takeOver(const engine::Scene& scene, float aspect) {
    if (mode_ == Mode::Orbit || mode_ == Mode::Fly) return;
    const engine::View current = view(scene, aspect);
    const bool explicitUp = mode_ == Mode::Start && start_.explicitCamera;
    free_ = OrbitCamera(explicitUp ? start_.explicitCamera->up : glm::vec3(0.0f, 1.0f, 0.0f));
    // Orbit about the scene's centre's depth; an orthographic camera turns
    // into a perspective one of the framing's field of view.
    const float distance = scene.bounds.empty() ? 1.0f : std::max(glm::length(scene.bounds.center() - current.eye), 1e-3f);
    const float fov = current.perspective ? 2.0f * std::atan(1.0f / std::abs(current.projection[1][1]))
                                          : cli::kFramingFovRadians;
    free_.setFromView(current.eye, current.forward, distance, fov);
    mode_ = Mode::Orbit;
}

void CameraRig::update(const CameraInput& input, const engine::Scene& scene, float aspect) {
    const bool dragging = (input.rotating || input.panning) && (input.drag.x != 0.0f || input.drag.y != 0.0f);
    if (!dragging && input.wheel == 0.0f && (mode_ != Mode::Fly || input.fly == glm::vec3(0.0f))) return;
    takeOver(scene, aspect);
    if (input.rotating) {
        if (mode_ == Mode::Fly) free_.look(input.drag.x, input.drag.y);
        else free_.orbit(input.drag.x, input.drag.y);
    }
    if (input.panning) free_.pan(input.drag.x, input.drag.y, input.viewportHeight);
    if (mode_ == Mode::Orbit) {
        free_.zoom(input.wheel);
    } else {
        flySpeedScale_ = std::clamp(flySpeedScale_ * std::pow(1.25f, input.wheel), 1e-3f, 1e3f);
        // A quarter of the scene's diagonal per second, so that a room and a
        // helmet both take a few seconds to cross.
        const float size = scene.bounds.empty() ? 1.0f : std::max(glm::length(scene.bounds.extent()), 1e-3f);
        const float speed = 0.25f * size * flySpeedScale_ * (input.fast ? 4.0f : 1.0f);
        free_.move(glm::clamp(input.fly, -1.0f, 1.0f) * speed * input.seconds);
    }
}

void CameraRig::frameScene(const engine::Scene& scene, float aspect) {
    free_ = OrbitCamera();
    free_.frame(scene.bounds, cli::kFramingFovRadians, aspect);
    mode_ = Mode::Orbit;
}

void CameraRig::toggleFly(const engine::Scene& scene, float aspect) {
    takeOver(scene, aspect);
    mode_ = mode_ == Mode::Fly ? Mode::Orbit : Mode::Fly;
}

bool CameraRig::stepSceneCamera(int step, const engine::Scene& scene, float aspect) {
    const int count = int(scene.cameraInstances.size());
    if (count == 0) return false;
    // Positions 0..count-1 are the scene's cameras, count the free camera.
    int position = count;
    if (mode_ == Mode::SceneCamera) position = sceneCamera_;
    else if (mode_ == Mode::Start && !start_.explicitCamera) position = start_.camera.value_or(0);
    position = ((position + step) % (count + 1) + (count + 1)) % (count + 1);
    if (position == count) {
        takeOver(scene, aspect);
    } else {
        sceneCamera_ = position;
        mode_ = Mode::SceneCamera;
    }
    return true;
}

std::string CameraRig::describe(const engine::Scene& scene) const {
    auto sceneCameraName = [&](int i) {
        const engine::Camera& camera = scene.cameras[size_t(scene.cameraInstances[size_t(i)].camera)];
        return "scene camera " + std::to_string(i) + (camera.name.empty() ? "" : " (" + camera.name + ")");
    };
    switch (mode_) {
        case Mode::Start:
            if (start_.explicitCamera) return "--eye camera";
            if (start_.camera) return sceneCameraName(*start_.camera);
            if (!scene.cameraInstances.empty()) return sceneCameraName(0);
            return "framed";
        case Mode::SceneCamera: return sceneCameraName(sceneCamera_);
        case Mode::Orbit: return "orbit";
        case Mode::Fly: return "fly";
    }
    return "";
}

}  // namespace viewer
