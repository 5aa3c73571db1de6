#pragma once
// --frames: each frame of a sequence posed, rendered and written, the write
// of one on a second thread while the next renders, with a progress line
// each on stderr.

#include <filesystem>

#include "options.h"

namespace engine {
class Context;
class LiveScene;
class Renderer;
class RenderTarget;
}  // namespace engine

struct SequenceDevice {
    const engine::Context& context;
    engine::Renderer& renderer;
    const engine::RenderTarget& target;
};

// Frame n of options.frames is the scene posed at n / fps through
// `animation`, seen through the view the tool chooses then. Returns the
// number of frames rendered (not skipped).
size_t renderSequence(const RenderOptions& options, const std::filesystem::path& scenePath, int animation,
                      const SequenceDevice& device, engine::LiveScene& scene);
