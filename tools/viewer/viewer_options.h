#pragma once
// The viewer's command line: the options it shares with render (scene,
// camera, drawing, device; their meaning is render's), and its own for the
// window and for running without a person.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/cli_values.h"
#include "common/scene_options.h"
#include "input.h"

namespace viewer {

enum class PresentMode { Fifo, FifoRelaxed, Mailbox, Immediate };
const char* nameOf(PresentMode mode);
// How frames reach the window (window_images.h).
enum class PresentPath { Auto, Swapchain, X11Shm };

// One step of a scripted sequence (a resize, a dropped file) is taken every
// this many frames.
constexpr uint32_t kScriptInterval = 8;
// With --frames, scene time advances by this much per frame (not by the
// clock), so that a run's images do not depend on how fast the machine is.
constexpr double kFixedTimeStep = 1.0 / 60.0;

// Chosen with reflect-frame-benchmark on the default scene: see the README.
constexpr uint32_t kDefaultProbeFacesPerFrame = 4;

struct ViewerOptions {
    cli::SceneOptions scene;  // width and height: the window's client size
    std::optional<uint32_t> frames;   // run this many frames, then exit
    std::string screenshot;           // at exit, the last presented image goes here
    PresentMode presentMode = PresentMode::Fifo;
    PresentPath presentPath = PresentPath::Auto;
    // Probe faces are captured again when what they see changes, at most
    // this many a frame (0: all that changed); see kDefaultProbeFacesPerFrame.
    engine::ProbeUpdate probeUpdate = engine::ProbeUpdate::OnChange;
    uint32_t probeFacesPerFrame = kDefaultProbeFacesPerFrame;
    // While anything moves, the main pass's resolution follows this frame
    // rate (DynamicResolution); 0: always full resolution.
    double targetFps = 30.0;
    bool overlay = true;
    bool pause = false;               // animations start paused
    bool reportMemory = false;
    std::vector<glm::uvec2> scriptResize;  // window sizes, one every kScriptInterval frames
    std::vector<std::string> scriptDrop;   // files dropped on the window, one every kScriptInterval frames
    std::vector<KeyPress> scriptKeys;      // keys pressed, one every kScriptInterval frames
    bool help = false;
    bool version = false;
};

// Throws cli::UsageError for anything it cannot make sense of.
ViewerOptions parseViewerOptions(int argc, const char* const* argv);
const std::string& viewerUsageText();

}  // namespace viewer
