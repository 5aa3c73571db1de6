// The free camera's maths: continuing from a view, orbit, pan, zoom, look
// and move do what a person expects, in the directions they expect.

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "orbit_camera.h"

namespace {

constexpr float kEps = 1e-4f;

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = kEps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// Where a world point lands on screen, in pixels from the centre (x right, y down).
glm::vec2 screenOffset(const engine::View& view, const glm::vec3& point, float height, float aspect) {
    const glm::vec4 clip = view.projection * view.view * glm::vec4(point, 1.0f);
    return glm::vec2(clip.x / clip.w * height * aspect, clip.y / clip.w * height) * 0.5f;
}

viewer::OrbitCamera startingAt(const glm::vec3& eye, const glm::vec3& forward, float distance) {
    viewer::OrbitCamera camera;
    camera.setFromView(eye, glm::normalize(forward), distance, glm::radians(45.0f));
    return camera;
}

TEST(OrbitCamera, ContinuesFromAnyViewWithoutAJump) {
    const glm::vec3 eye(1, 2, 3), forward = glm::normalize(glm::vec3(-1, -1, -2));
    const viewer::OrbitCamera camera = startingAt(eye, forward, 5.0f);
    expectNear(camera.eye(), eye);
    expectNear(camera.forward(), forward);
    expectNear(camera.target(), eye + forward * 5.0f);
}

TEST(OrbitCamera, DraggingRightCarriesTheEyeLeftAroundTheTarget) {
    viewer::OrbitCamera camera = startingAt({0, 0, 5}, {0, 0, -1}, 5.0f);
    const glm::vec3 right = camera.right(), eye = camera.eye(), target = camera.target();
    camera.orbit(60.0f, 0.0f);
    EXPECT_LT(glm::dot(camera.eye() - eye, right), -0.1f);
    EXPECT_NEAR(glm::length(camera.eye() - target), 5.0f, kEps);
    expectNear(camera.target(), target);
    // The scene turns with the mouse: the target stays in the middle.
    expectNear(glm::normalize(target - camera.eye()), camera.forward());
}

TEST(OrbitCamera, DraggingDownRaisesTheEyeAndStopsShortOfThePole) {
    viewer::OrbitCamera camera = startingAt({0, 0, 5}, {0, 0, -1}, 5.0f);
    camera.orbit(0.0f, 40.0f);
    EXPECT_GT(camera.eye().y, 0.5f);
    camera.orbit(0.0f, 1e5f);
    EXPECT_LT(std::abs(glm::dot(camera.forward(), glm::vec3(0, 1, 0))), 0.9999f);
    const engine::View view = camera.view(1.0f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(view.view[c][r]));
}

TEST(OrbitCamera, PanningKeepsThePointUnderTheCursor) {
    viewer::OrbitCamera camera = startingAt({0.5f, 1, 4}, {0, -0.2f, -1}, 4.0f);
    const glm::vec3 grabbed = camera.target();
    const float height = 480.0f, aspect = 4.0f / 3.0f;
    camera.pan(100.0f, -30.0f, height);
    const glm::vec2 moved = screenOffset(camera.view(aspect), grabbed, height, aspect);
    EXPECT_NEAR(moved.x, 100.0f, 0.05f);
    EXPECT_NEAR(moved.y, -30.0f, 0.05f);
}

TEST(OrbitCamera, ZoomApproachesTheTarget) {
    viewer::OrbitCamera camera = startingAt({0, 0, 10}, {0, 0, -1}, 10.0f);
    camera.zoom(2.0f);
    EXPECT_NEAR(camera.distance(), 10.0f * 0.85f * 0.85f, kEps);
    expectNear(camera.target(), {0, 0, 0});
    camera.zoom(-2.0f);
    EXPECT_NEAR(camera.distance(), 10.0f, 1e-3f);
}

TEST(OrbitCamera, LookingAroundKeepsTheEyeAndFollowsTheMouse) {
    viewer::OrbitCamera camera = startingAt({0, 1, 5}, {0, 0, -1}, 5.0f);
    const glm::vec3 eye = camera.eye(), right = camera.right();
    camera.look(50.0f, 0.0f);
    expectNear(camera.eye(), eye);
    EXPECT_GT(glm::dot(camera.forward(), right), 0.1f);  // mouse right: the view turns right
    camera.look(0.0f, 50.0f);
    EXPECT_LT(camera.forward().y, -0.1f);  // mouse down: the view turns down
    expectNear(camera.eye(), eye);
}

TEST(OrbitCamera, MovingFollowsTheCameraAxes) {
    viewer::OrbitCamera camera = startingAt({0, 0, 5}, {0, 0, -1}, 5.0f);
    camera.move({0.0f, 0.0f, 2.0f});
    expectNear(camera.eye(), {0, 0, 3});
    camera.move({1.0f, 0.5f, 0.0f});
    expectNear(camera.eye(), {1, 0.5f, 3});
}

TEST(OrbitCamera, FramingLooksFromWhereTheAutomaticFramingLooks) {
    engine::Bounds bounds;
    bounds.extend(glm::vec3(-1, 0, -2));
    bounds.extend(glm::vec3(3, 2, 1));
    viewer::OrbitCamera camera;
    camera.frame(bounds, glm::radians(45.0f), 1.5f);
    const engine::View framed = engine::viewFramingBounds(bounds, glm::radians(45.0f), 1.5f);
    expectNear(camera.eye(), framed.eye, 1e-3f);
    expectNear(camera.target(), bounds.center());
    expectNear(camera.forward(), framed.forward, 1e-4f);
}

TEST(OrbitCamera, OrbitsAboutTheUpAxisItWasGiven) {
    const glm::vec3 up(0, 0, 1);
    viewer::OrbitCamera camera(up);
    camera.setFromView({4, 0, 1}, glm::normalize(glm::vec3(-4, 0, -1)), glm::length(glm::vec3(4, 0, 1)), 0.8f);
    expectNear(camera.eye(), {4, 0, 1});
    const float height = glm::dot(camera.eye() - camera.target(), up);
    camera.orbit(123.0f, 0.0f);
    EXPECT_NEAR(glm::dot(camera.eye() - camera.target(), up), height, kEps);
    EXPECT_GT(glm::dot(glm::vec3(glm::inverse(camera.view(1.0f).view)[1]), up), 0.5f);  // the picture stays upright
}

}  // namespace
