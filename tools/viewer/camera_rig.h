#pragma once
// Which camera the viewer looks through, and how input moves it: first the
// view render would choose (so that a screenshot matches the CLI), a scene
// camera (following its animation), or the free camera in orbit or fly mode.
// Moving the mouse over a fixed view hands it to the free camera from where
// it is. No window here: the caller turns input into CameraInput.

#include <string>

#include <glm/glm.hpp>

#include "common/scene_options.h"
#include "orbit_camera.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/scene.h"

namespace viewer {

struct CameraInput {
    glm::vec2 drag{0.0f};      // cursor movement this frame, pixels, y down
    bool rotating = false;     // left button held: orbit, or look around in fly mode
    bool panning = false;      // right or middle button held
    float wheel = 0.0f;        // steps: zoom, or fly speed in fly mode
    glm::vec3 fly{0.0f};       // fly mode: right, up, forward, each -1..1
    bool fast = false;         // fly four times as fast
    float seconds = 0.0f;      // this frame's duration, for flying
    float viewportHeight = 1.0f;
};

class CameraRig {
public:
    enum class Mode { Start, SceneCamera, Orbit, Fly };

    // For a newly opened scene: `commandLine` (its --camera, --eye...) for
    // the first one, null for scenes opened later. Throws engine::Error for
    // a --camera the scene lacks.
    void reset(const engine::Scene& scene, const cli::SceneOptions* commandLine, float aspect);
    void update(const CameraInput& input, const engine::Scene& scene, float aspect);
    engine::View view(const engine::Scene& scene, float aspect) const;

    // The whole scene in view, orbiting its centre.
    void frameScene(const engine::Scene& scene, float aspect);
    void toggleFly(const engine::Scene& scene, float aspect);
    // Steps through the scene's cameras, then the free camera; false when
    // the scene has none.
    bool stepSceneCamera(int step, const engine::Scene& scene, float aspect);

    Mode mode() const { return mode_; }
    std::string describe(const engine::Scene& scene) const;

private:
    // The free camera continues from what is shown now.
    void takeOver(const engine::Scene& scene, float aspect);

    Mode mode_ = Mode::Start;
    cli::SceneOptions start_;   // only the camera options matter
    int sceneCamera_ = 0;       // in SceneCamera mode
    OrbitCamera free_;
    float flySpeedScale_ = 1.0f;
};

}  // namespace viewer
