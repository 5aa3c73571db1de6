#pragma once
// A sequence (--frames, --turntable): each frame posed, rendered and
// written, the write of one on a second thread while the next renders, with
// a progress line on stderr for each once its file is written (or found,
// with --skip-existing); with --video, each frame also encoded into one
// video, which is named once complete.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "options.h"
#include "shots.h"

// Throws, before any work, where a frame's image or the video cannot be
// written.
void requireSequenceOutputs(const RenderOptions& options, const std::filesystem::path& scenePath,
                            const ShotCamera& camera);

// The frames of options.frames still to render: with --skip-existing, those
// whose file does not exist, each left out given its progress line.
std::vector<uint32_t> framesToRender(const RenderOptions& options, const std::filesystem::path& scenePath,
                                     const ShotCamera& camera);

struct ProbeFaceCount {
    uint64_t captured = 0;
    uint64_t shown = 0;  // faces (hemispheres of a warped paraboloid) the frames' probes held
};

// Frame n is the scene posed at n / fps through `animation`, seen through
// the shot's view then. Probe faces are captured again only where what they
// see changed: how many were, of those shown.
ProbeFaceCount renderSequence(const RenderOptions& options, const Shot& shot, const std::vector<uint32_t>& frames,
                              const ShotDevice& device, engine::LiveScene& scene);
