#pragma once
// Rendering one frame offscreen and reading it back: what the CLI and the
// tests do.

#include "reflect/image/image_io.h"
#include "reflect/scene/camera.h"
#include "reflect/scene/render_settings.h"

namespace engine {

class Context;
class LiveScene;
class Renderer;
class RenderTarget;

Pixels renderToPixels(const Context& context, Renderer& renderer, LiveScene& scene, const RenderTarget& target,
                      const View& view, const RenderSettings& settings);

}  // namespace engine
