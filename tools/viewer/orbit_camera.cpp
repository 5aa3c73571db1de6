#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace viewer {
namespace {

// Short of the poles, where yaw would lose its meaning.
constexpr float kMaxPitch = 1.55f;

}  // namespace

OrbitCamera::OrbitCamera(const glm::vec3& up) : up_(glm::normalize(up)) {
    // Yaw 0 looks along -Z where the up axis allows it, so that the default
    // frame matches glTF's "camera looks down -Z".
    glm::vec3 front = glm::vec3(0, 0, 1) - up_ * glm::dot(glm::vec3(0, 0, 1), up_);
    if (glm::length(front) < 1e-3f) front = glm::vec3(1, 0, 0) - up_ * glm::dot(glm::vec3(1, 0, 0), up_);
    front0_ = glm::normalize(front);
    right0_ = glm::cross(up_, front0_);
}

glm::vec3 OrbitCamera::direction() const {
    return std::cos(pitch_) * (std::cos(yaw_) * front0_ + std::sin(yaw_) * right0_) + std::sin(pitch_) * up_;
}

glm::vec3 OrbitCamera::eye() const { return target_ + distance_ * direction(); }
glm::vec3 OrbitCamera::forward() const { return -direction(); }
glm::vec3 OrbitCamera::right() const { return glm::normalize(glm::cross(forward(), up_)); }

void OrbitCamera::setFromView(const glm::vec3& eye, const glm::vec3& forward, float distance, float yfovRadians) {
    const glm::vec3 d = -glm::normalize(forward);
    pitch_ = std::clamp(std::asin(std::clamp(glm::dot(d, up_), -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    yaw_ = std::atan2(glm::dot(d, right0_), glm::dot(d, front0_));
    distance_ = std::max(distance, 1e-4f);
    fov_ = yfovRadians;
    // The eye is kept where it was (pitch clamping aside): the target moves.
    target_ = eye - distance_ * direction();
}

void OrbitCamera::frame(const engine::Bounds& bounds, float yfovRadians, float aspect) {
    const engine::View framed = engine::viewFramingBounds(bounds, yfovRadians, aspect);
    const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
    setFromView(framed.eye, framed.forward, glm::length(center - framed.eye), yfovRadians);
    target_ = center;
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
    yaw_ -= dxPixels * kRadiansPerPixel;
    pitch_ = std::clamp(pitch_ + dyPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeightPixels) {
    // World units per pixel at the target's depth.
    const float scale = 2.0f * distance_ * std::tan(fov_ * 0.5f) / std::max(viewportHeightPixels, 1.0f);
    const glm::vec3 r = right(), u = glm::cross(r, forward());
    target_ += (-dxPixels * r + dyPixels * u) * scale;
}

void OrbitCamera::zoom(float steps) {
    distance_ = std::clamp(distance_ * std::pow(0.85f, steps), 1e-4f, 1e7f);
}

void OrbitCamera::look(float dxPixels, float dyPixels) {
    const glm::vec3 e = eye();
    orbit(dxPixels, dyPixels);  // the same angles turn, about the eye instead of the target
    target_ = e - distance_ * direction();
}

void OrbitCamera::move(const glm::vec3& rightUpForward) {
    const glm::vec3 r = right(), u = glm::cross(r, forward());
    target_ += rightUpForward.x * r + rightUpForward.y * u + rightUpForward.z * forward();
}

engine::View OrbitCamera::view(float aspect) const {
    return engine::viewLookAt(eye(), target_, up_, fov_, aspect);
}

}  // namespace viewer
