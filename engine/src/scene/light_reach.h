#pragma once
// Which of a frame's punctual lights can reach a draw: the mesh shader
// loops over only those, since on lavapipe a light costs its whole
// shading in every fragment, even where its range or cone gives nothing.

#include <cstdint>

#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"

namespace engine {

// Bit i set: the frame's light i (as frameUniforms packs them: the scene's
// first kMaxLights light instances, or the key light of a scene without
// any) may light some point of `worldBounds`. A bit is clear only where the
// light's range or outer cone gives every point of the bounds exactly
// nothing.
uint32_t lightsReaching(const Scene& scene, const Bounds& worldBounds);

// The axis-aligned box around `bounds` (in the space `world` maps from) in world space.
Bounds worldBounds(const Bounds& bounds, const glm::mat4& world);

}  // namespace engine
