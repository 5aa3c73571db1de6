#pragma once
// glTF animations: posing a scene at a moment in time.

#include "reflect/scene/scene.h"

namespace engine {

// Poses every animated node at `seconds` (each animation loops over its own
// duration; before a channel's first key it holds the first value), then
// updates world transforms, the instances and the scene's bounds.
void animateScene(Scene& scene, float seconds);

}  // namespace engine
