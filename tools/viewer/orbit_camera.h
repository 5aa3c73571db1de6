#pragma once
// The viewer's free camera: orbiting a target point (rotate, zoom, pan) or
// flying (look around, move). Both modes share one state, a target, a
// distance and two angles about an up axis, so that switching between them
// keeps the picture where it is. Pure maths, tested on its own.

#include <glm/glm.hpp>

#include "reflect/scene/camera.h"
#include "reflect/scene/scene.h"

namespace viewer {

class OrbitCamera {
public:
    // Radians per pixel of mouse movement, for orbiting and for looking.
    static constexpr float kRadiansPerPixel = 0.005f;

    explicit OrbitCamera(const glm::vec3& up = {0.0f, 1.0f, 0.0f});

    // Continues from any view: the eye stays, and the orbit's target is
    // `distance` ahead of it.
    void setFromView(const glm::vec3& eye, const glm::vec3& forward, float distance, float yfovRadians);
    // The whole of `bounds` in view, from where the automatic framing looks.
    void frame(const engine::Bounds& bounds, float yfovRadians, float aspect);

    // Orbit mode: dragging right carries the eye to its left around the
    // target (the scene turns with the mouse); dragging down raises the eye.
    void orbit(float dxPixels, float dyPixels);
    // Moves the target (and eye) so that the point under the cursor follows it.
    void pan(float dxPixels, float dyPixels, float viewportHeightPixels);
    // Positive steps move the eye closer to the target.
    void zoom(float steps);

    // Fly mode: the eye stays; mouse right turns the view right, mouse down
    // turns it down.
    void look(float dxPixels, float dyPixels);
    // Moves eye and target along the camera's right, up and forward axes by
    // `amount` (world units each).
    void move(const glm::vec3& rightUpForward);

    glm::vec3 eye() const;
    glm::vec3 forward() const;
    glm::vec3 right() const;
    const glm::vec3& target() const { return target_; }
    float distance() const { return distance_; }
    float fov() const { return fov_; }
    engine::View view(float aspect) const;

private:
    glm::vec3 direction() const;  // unit vector from the target toward the eye

    glm::vec3 up_, front0_, right0_;  // the orbit's frame: yaw 0, pitch 0 puts the eye at target + front0
    glm::vec3 target_{0.0f};
    float distance_ = 1.0f;
    float yaw_ = 0.0f, pitch_ = 0.0f;
    float fov_ = 0.785398163f;
};

}  // namespace viewer
