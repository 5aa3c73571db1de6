#pragma once
// Camera maths: view and projection matrices for Vulkan (y down in the
// framebuffer, depth 0..1) with reversed depth (1 at the near plane, 0 at the
// far plane or at infinity), which keeps float depth precise far away.

#include <glm/glm.hpp>

#include "reflect/scene/scene.h"

namespace engine {

struct View {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    bool perspective = true;
};

// zfar 0: an infinite far plane.
glm::mat4 perspectiveReverseZ(float yfov, float aspect, float znear, float zfar);
glm::mat4 orthographicReverseZ(float xmag, float ymag, float znear, float zfar);

// The camera of a scene's camera instance, at the output's aspect ratio.
View viewFromSceneCamera(const Scene& scene, const CameraInstance& instance, float aspect);

// A perspective view from eye toward target.
View viewLookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float yfov, float aspect,
                float znear = 0.0f, float zfar = 0.0f);

// A perspective view that fits the bounds into the frame, seen from the
// front (+Z), a little from above and to the right.
View viewFramingBounds(const Bounds& bounds, float yfov, float aspect);

// viewFramingBounds turned `angle` radians about the vertical axis through
// the bounds' centre (counter-clockwise seen from above), at a distance that
// keeps the bounds in frame at every angle: a turntable's camera.
View viewOrbitingBounds(const Bounds& bounds, float yfov, float aspect, float angle);

}  // namespace engine
