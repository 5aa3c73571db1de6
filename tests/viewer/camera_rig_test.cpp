// Which camera the viewer looks through: first exactly what render would
// choose, then scene cameras in turn, and the free camera continuing from
// whatever was shown.

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "camera_rig.h"
#include "common/scene_view.h"
#include "reflect/base/error.h"

namespace {

engine::Scene sceneWithCameras(int count) {
    engine::Scene scene;
    scene.bounds.extend(glm::vec3(-1.0f));
    scene.bounds.extend(glm::vec3(1.0f));
    for (int i = 0; i < count; ++i) {
        engine::Camera camera;
        camera.name = "camera" + std::to_string(i);
        camera.yfov = 0.6f + 0.1f * float(i);
        scene.cameras.push_back(camera);
        scene.cameraInstances.push_back({-1, i, glm::translate(glm::mat4(1.0f), glm::vec3(float(i), 0.0f, 6.0f))});
    }
    return scene;
}

void expectSameView(const engine::View& a, const engine::View& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(a.view[c][r], b.view[c][r], 1e-5f);
            EXPECT_NEAR(a.projection[c][r], b.projection[c][r], 1e-5f);
        }
}

TEST(CameraRig, StartsWithTheViewRenderChooses) {
    const float aspect = 4.0f / 3.0f;
    cli::SceneOptions options;
    viewer::CameraRig rig;

    const engine::Scene withCameras = sceneWithCameras(2);
    rig.reset(withCameras, &options, aspect);
    expectSameView(rig.view(withCameras, aspect), cli::chooseView(options, withCameras, aspect));
    options.camera = 1;
    rig.reset(withCameras, &options, aspect);
    expectSameView(rig.view(withCameras, aspect), cli::chooseView(options, withCameras, aspect));
    EXPECT_EQ(rig.describe(withCameras), "scene camera 1 (camera1)");

    options.camera.reset();
    options.explicitCamera = cli::ExplicitCamera{{3, 2, 1}, {0, 0, 0}, {0, 1, 0}, 30.0f};
    rig.reset(withCameras, &options, aspect);
    expectSameView(rig.view(withCameras, aspect), cli::chooseView(options, withCameras, aspect));

    const engine::Scene framed = sceneWithCameras(0);
    rig.reset(framed, nullptr, aspect);
    expectSameView(rig.view(framed, aspect), engine::viewFramingBounds(framed.bounds, cli::kFramingFovRadians, aspect));
}

TEST(CameraRig, ACameraTheSceneLacksIsAnError) {
    cli::SceneOptions options;
    options.camera = 3;
    viewer::CameraRig rig;
    EXPECT_THROW(rig.reset(sceneWithCameras(1), &options, 1.0f), engine::Error);
}

TEST(CameraRig, TheFreeCameraContinuesFromTheSceneCamera) {
    const engine::Scene scene = sceneWithCameras(1);
    viewer::CameraRig rig;
    rig.reset(scene, nullptr, 1.0f);
    const engine::View before = rig.view(scene, 1.0f);
    rig.toggleFly(scene, 1.0f);
    EXPECT_EQ(rig.mode(), viewer::CameraRig::Mode::Fly);
    const engine::View after = rig.view(scene, 1.0f);
    EXPECT_NEAR(glm::length(after.eye - before.eye), 0.0f, 1e-4f);
    EXPECT_GT(glm::dot(after.forward, before.forward), 0.99999f);
    // The scene camera's field of view carries over.
    EXPECT_NEAR(after.projection[1][1], before.projection[1][1], 1e-4f);
}

TEST(CameraRig, DraggingOverAFixedViewHandsItToTheOrbitCamera) {
    const engine::Scene scene = sceneWithCameras(1);
    viewer::CameraRig rig;
    rig.reset(scene, nullptr, 1.0f);
    viewer::CameraInput input;
    input.drag = {20.0f, 0.0f};
    input.rotating = true;
    rig.update(input, scene, 1.0f);
    EXPECT_EQ(rig.mode(), viewer::CameraRig::Mode::Orbit);
    // Orbiting about the scene's centre keeps the eye's distance to it.
    EXPECT_NEAR(glm::length(rig.view(scene, 1.0f).eye), 6.0f, 1e-3f);
}

TEST(CameraRig, StepsThroughTheSceneCamerasThenTheFreeCamera) {
    const engine::Scene scene = sceneWithCameras(2);
    viewer::CameraRig rig;
    rig.reset(scene, nullptr, 1.0f);  // looking through camera 0
    ASSERT_TRUE(rig.stepSceneCamera(1, scene, 1.0f));
    EXPECT_EQ(rig.describe(scene), "scene camera 1 (camera1)");
    ASSERT_TRUE(rig.stepSceneCamera(1, scene, 1.0f));
    EXPECT_EQ(rig.mode(), viewer::CameraRig::Mode::Orbit);
    EXPECT_NEAR(rig.view(scene, 1.0f).eye.x, 1.0f, 1e-4f);  // from camera 1's place
    ASSERT_TRUE(rig.stepSceneCamera(1, scene, 1.0f));
    EXPECT_EQ(rig.describe(scene), "scene camera 0 (camera0)");
    ASSERT_TRUE(rig.stepSceneCamera(-1, scene, 1.0f));
    EXPECT_EQ(rig.mode(), viewer::CameraRig::Mode::Orbit);
    EXPECT_FALSE(rig.stepSceneCamera(1, sceneWithCameras(0), 1.0f));
}

TEST(CameraRig, SceneCamerasFollowTheirAnimation) {
    engine::Scene scene = sceneWithCameras(2);
    viewer::CameraRig rig;
    rig.reset(scene, nullptr, 1.0f);
    rig.stepSceneCamera(1, scene, 1.0f);
    scene.cameraInstances[1].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 3.0f, 6.0f));
    EXPECT_NEAR(rig.view(scene, 1.0f).eye.y, 3.0f, 1e-5f);
}

TEST(CameraRig, FlyingCoversAQuarterOfTheScenesDiagonalPerSecond) {
    const engine::Scene scene = sceneWithCameras(1);  // a 2x2x2 box: diagonal 2*sqrt(3)
    viewer::CameraRig rig;
    rig.reset(scene, nullptr, 1.0f);
    rig.toggleFly(scene, 1.0f);
    const glm::vec3 start = rig.view(scene, 1.0f).eye;
    viewer::CameraInput input;
    input.fly = {0.0f, 0.0f, 1.0f};
    input.seconds = 1.0f;
    rig.update(input, scene, 1.0f);
    const glm::vec3 moved = rig.view(scene, 1.0f).eye - start;
    EXPECT_NEAR(moved.z, -0.5f * std::sqrt(3.0f), 1e-3f);
    input.fast = true;
    rig.update(input, scene, 1.0f);
    EXPECT_NEAR(rig.view(scene, 1.0f).eye.z - start.z, -2.5f * std::sqrt(3.0f), 1e-3f);
}

}  // namespace
