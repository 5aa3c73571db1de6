#pragma once
// --frames: each frame of a sequence posed, rendered and written, the write
// of one on a second thread while the next renders, with a progress line on
// stderr for each once its file is written (or found, with --skip-existing).

#include <cstdint>
#include <filesystem>
#include <vector>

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

// The frames of options.frames still to render: with --skip-existing, those
// whose file does not exist, each left out given its progress line.
std::vector<uint32_t> framesToRender(const RenderOptions& options, const std::filesystem::path& scenePath);

// Frame n is the scene posed at n / fps through `animation`, seen through
// the view the tool chooses then.
void renderSequence(const RenderOptions& options, const std::filesystem::path& scenePath,
                    const std::vector<uint32_t>& frames, int animation, const SequenceDevice& device,
                    engine::LiveScene& scene);
