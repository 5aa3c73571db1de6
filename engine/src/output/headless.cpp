#include "reflect/output/headless.h"

#include "reflect/output/readback.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/vulkan/commands.h"

namespace engine {

Pixels renderToPixels(const Context& context, Renderer& renderer, LiveScene& scene, const RenderTarget& target,
                      const View& view, const RenderSettings& settings) {
    Readback readback(context, target.width(), target.height());
    OneShotCommands commands(context);
    commands.run([&](VkCommandBuffer cmd) {
        renderer.record(cmd, 0, target, scene, view, settings);
        readback.record(cmd, target.color().handle());
    });
    return readback.pixels();
}

}  // namespace engine
