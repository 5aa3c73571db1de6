#include "reflect/scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace engine {

glm::mat4 perspectiveReverseZ(float yfov, float aspect, float znear, float zfar) {
    const float f = 1.0f / std::tan(yfov * 0.5f);
    glm::mat4 p(0.0f);
    p[0][0] = f / aspect;
    p[1][1] = -f;  // Vulkan's framebuffer y points down
    p[2][3] = -1.0f;
    if (zfar > 0.0f) {  // depth = (a z + b) / -z: 1 at -znear, 0 at -zfar
        p[2][2] = znear / (zfar - znear);
        p[3][2] = znear * zfar / (zfar - znear);
    } else {            // depth = znear / -z: 1 at -znear, 0 at infinity
        p[3][2] = znear;
    }
    return p;
}

glm::mat4 orthographicReverseZ(float xmag, float ymag, float znear, float zfar) {
    glm::mat4 p(1.0f);
    p[0][0] = 1.0f / xmag;
    p[1][1] = -1.0f / ymag;
    p[2][2] = 1.0f / (zfar - znear);  // depth = (z + zfar) / (zfar - znear)
    p[3][2] = zfar / (zfar - znear);
    return p;
}

View viewFromSceneCamera(const Scene& scene, const CameraInstance& instance, float aspect) {
    const Camera& camera = scene.cameras[instance.camera];
    // Camera nodes may carry scale; only their rotation and position count.
    const glm::mat4& m = instance.world;
    View v;
    v.eye = glm::vec3(m[3]);
    v.forward = glm::normalize(-glm::vec3(m[2]));
    v.up = glm::normalize(glm::vec3(m[1]));
    v.view = glm::lookAt(v.eye, v.eye + v.forward, v.up);
    if (camera.type == Camera::Type::Perspective) {
        v.projection = perspectiveReverseZ(camera.yfov, aspect, camera.znear, camera.zfar);
    } else {
        v.perspective = false;
        // Keep ymag and fit x to the output so that circles stay round.
        v.projection = orthographicReverseZ(camera.ymag * aspect, camera.ymag, camera.znear, camera.zfar);
    }
    return v;
}

View viewLookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float yfov, float aspect,
                float znear, float zfar) {
    View v;
    v.eye = eye;
    v.forward = glm::normalize(target - eye);
    // An up vector parallel to the view direction has no meaning: pick another.
    glm::vec3 u = glm::normalize(up);
    if (std::abs(glm::dot(u, v.forward)) > 0.999f) u = std::abs(v.forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    v.view = glm::lookAt(eye, target, u);
    v.up = glm::vec3(glm::inverse(v.view)[1]);
    if (znear <= 0.0f) znear = std::max(glm::length(target - eye) * 1e-3f, 1e-4f);
    v.projection = perspectiveReverseZ(yfov, aspect, znear, zfar);
    return v;
}

View viewFramingBounds(const Bounds& bounds, float yfov, float aspect) {
    const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
    const glm::vec3 extent = bounds.empty() ? glm::vec3(1.0f) : glm::max(bounds.extent(), glm::vec3(1e-4f));
    const glm::vec3 direction = glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f));  // from the centre toward the eye
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), direction));
    const glm::vec3 up = glm::cross(direction, right);
    const float tanY = std::tan(yfov * 0.5f), tanX = tanY * aspect;
    // The nearest eye distance at which every corner of the box is inside
    // the frustum: a corner at (x, y) across and z toward the eye needs
    // distance >= z + |x| / tanX and >= z + |y| / tanY.
    float distance = 0.0f, nearest = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner = center + 0.5f * extent * glm::vec3((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
        const glm::vec3 o = corner - center;
        const float x = glm::dot(o, right), y = glm::dot(o, up), z = glm::dot(o, direction);
        distance = std::max({distance, z + std::abs(x) / tanX, z + std::abs(y) / tanY});
        nearest = std::max(nearest, z);
    }
    distance *= 1.05f;  // a little air around the subject
    const float radius = glm::length(extent) * 0.5f;
    return viewLookAt(center + direction * distance, center, {0, 1, 0}, yfov, aspect,
                      std::max(distance - nearest, 0.0f) * 0.5f + radius * 1e-3f, 0.0f);
}

View viewOrbitingBounds(const Bounds& bounds, float yfov, float aspect, float angle) {
    // Turning, the bounds sweep a cylinder about the vertical axis, which
    // fits in a square box whichever way it turns: framed once from the
    // front, that box is in frame from every angle, at the same distance.
    Bounds swept = bounds;
    if (!bounds.empty()) {
        const glm::vec3 center = bounds.center(), extent = bounds.extent();
        const float radius = 0.5f * std::hypot(extent.x, extent.z);
        swept.min = center - glm::vec3(radius, 0.5f * extent.y, radius);
        swept.max = center + glm::vec3(radius, 0.5f * extent.y, radius);
    }
    const View front = viewFramingBounds(swept, yfov, aspect);
    const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center(), axis(0.0f, 1.0f, 0.0f);
    const glm::mat3 turn(glm::rotate(glm::mat4(1.0f), angle, axis));
    View v = front;
    v.eye = center + turn * (front.eye - center);
    v.forward = turn * front.forward;
    v.up = turn * front.up;
    // The camera turned by `angle` sees the world turned by -angle.
    v.view = front.view * glm::translate(glm::mat4(1.0f), center) * glm::rotate(glm::mat4(1.0f), -angle, axis) *
             glm::translate(glm::mat4(1.0f), -center);
    return v;
}

}  // namespace engine
