#pragma once
// How both tools choose the first view of a scene: --eye/--target, else
// --camera N, else the scene's first camera, else a view that frames the
// scene's bounds.

#include "common/scene_options.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/scene.h"

namespace cli {

// The vertical field of view of the automatic framing, in radians.
constexpr float kFramingFovRadians = 0.785398163f;  // 45 degrees

// Throws engine::Error when --camera names a camera the scene lacks, or
// --eye equals --target.
engine::View chooseView(const SceneOptions& options, const engine::Scene& scene, float aspect);

}  // namespace cli
