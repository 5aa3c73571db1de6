#include "viewer_options.h"

#include <map>

#include "controls.h"

namespace viewer {
namespace {

// "WxH,WxH,...": each side 1 to 16384.
std::vector<glm::uvec2> parseSizes(const std::string& option, const std::string& text) {
    std::vector<glm::uvec2> sizes;
    size_t start = 0;
    while (start <= text.size()) {
        size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t x = item.find('x');
        if (x == std::string::npos) throw cli::UsageError(option + " expects WxH[,WxH...], not '" + text + "'");
        sizes.emplace_back(uint32_t(cli::parseInt(option, item.substr(0, x), 1, 16384)),
                           uint32_t(cli::parseInt(option, item.substr(x + 1), 1, 16384)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return sizes;
}

KeyPress parseKey(const std::string& option, const std::string& text) {
    if (std::optional<KeyPress> press = keyPressNamed(text)) return *press;
    throw cli::UsageError(option + " expects a key as the help names it (P, F12, Shift+G, Space, Esc, ...), not '" +
                          text + "'");
}

}  // namespace

const char* nameOf(PresentMode mode) {
    switch (mode) {
        case PresentMode::Fifo: return "fifo";
        case PresentMode::FifoRelaxed: return "fifo-relaxed";
        case PresentMode::Mailbox: return "mailbox";
        case PresentMode::Immediate: return "immediate";
    }
    return "?";
}

const std::string& viewerUsageText() {
    static const std::string text = std::string(R"(usage: reflect-viewer [SCENE.gltf|SCENE.glb] [options]

Shows a glTF 2.0 scene in a window, live. With no scene, the project's
default scene; drop a .gltf or .glb file on the window to open it. Press H in
the window for the keys.

  --width N, --height N  the window's client size (default 1280x720)
)") + cli::sceneOptionsUsage(R"(  --aa MODE              anti-aliasing: fxaa (default: a post pass over the
                         single-sampled frame, which costs a fraction of
                         multisampling on a CPU device), none, msaa2, msaa4
                         or msaa8 (multisampling); X in the window turns FXAA
                         on and off. (ssaa2 and ssaa4 are reflect-render's,
                         for stills.)
)") +
                                    R"(
The window, and runs without a person:
  --present-mode MODE    a swapchain's: fifo (default), fifo-relaxed, mailbox
                         or immediate
  --present-via PATH     how frames reach the window: auto (default: x11-shm
                         for a CPU device on an X server without DRI3, such
                         as Xvfb or Xvnc, where the driver would send each
                         frame through the X socket; else swapchain),
                         swapchain (a Vulkan swapchain, in --present-mode) or
                         x11-shm (X shared memory, each frame shown as soon
                         as it is drawn)
  --probe-update POLICY  on-change (default: a probe face is captured again
                         when something it sees moves or changes), always
                         (every face, in turn under the limit below) or once
  --probe-faces-per-frame N
                         at most N (1 to 6, or 0: no limit) changed probe
                         faces captured a frame, those waiting longest first
                         (default )" +
                                    std::to_string(kDefaultProbeFacesPerFrame) + R"(); a face's first capture is
                         never held back
  --target-fps F         while the camera or the scene moves, draw the scene
                         at a lower resolution (down to 5/16 of each side),
                         upscaled, with simplified meshes where they stray
                         at most a pixel of it, to keep F frames a second,
                         and fit the probe faces in the same budget; full
                         resolution 0.25 s after everything stops (default
                         30; 0: always full; with FXAA off, always full)
  --pause                start with the animations paused (with --time: at
                         that pose; without: the rest pose)
  --no-overlay           hide the overlay panel (Tab shows it)
  --frames N             draw N frames, then exit; scene time advances 1/60 s
                         a frame instead of by the clock
  --screenshot FILE      on exit, write the last presented image (the overlay
                         included, if shown) to FILE (.png, .jpg, ...)
  --script-resize WxH,.. resize the window to each size in turn, one every 8
                         frames (for tests)
  --script-drop FILE     open FILE as if dropped on the window, after 8 frames;
                         repeated, one every 8 frames (for tests)
  --script-key KEY       press KEY, named as in the key help (P, Shift+G, Esc,
                         ...), after 8 frames; repeated, one every 8 frames
                         (for tests)
  --report-memory        print the resident memory at frame N/4 and at exit
  -h, --help             this text
  --version              the version
)";
    return text;
}

ViewerOptions parseViewerOptions(int argc, const char* const* argv) {
    ViewerOptions o;
    o.scene.antiAliasing = cli::AntiAliasing::Fxaa;
    cli::SceneOptionParser shared(o.scene);
    cli::forEachArgument(argc, argv, [&](const std::string& arg, const std::function<std::string()>& value) {
        if (arg == "-h" || arg == "--help") o.help = true;
        else if (arg == "--version") o.version = true;
        else if (arg == "--frames") o.frames = uint32_t(cli::parseInt(arg, value(), 1, 100000000));
        else if (arg == "--screenshot") o.screenshot = value();
        else if (arg == "--present-mode")
            o.presentMode = cli::parseChoice<PresentMode>(arg, value(),
                                                          {{"fifo", PresentMode::Fifo},
                                                           {"fifo-relaxed", PresentMode::FifoRelaxed},
                                                           {"mailbox", PresentMode::Mailbox},
                                                           {"immediate", PresentMode::Immediate}});
        else if (arg == "--present-via")
            o.presentPath = cli::parseChoice<PresentPath>(
                arg, value(),
                {{"auto", PresentPath::Auto}, {"swapchain", PresentPath::Swapchain}, {"x11-shm", PresentPath::X11Shm}});
        else if (arg == "--probe-update")
            o.probeUpdate = cli::parseChoice<engine::ProbeUpdate>(arg, value(),
                                                                   {{"on-change", engine::ProbeUpdate::OnChange},
                                                                    {"always", engine::ProbeUpdate::Always},
                                                                    {"once", engine::ProbeUpdate::Once}});
        else if (arg == "--probe-faces-per-frame") o.probeFacesPerFrame = uint32_t(cli::parseInt(arg, value(), 0, 6));
        else if (arg == "--target-fps") {
            o.targetFps = cli::parseFloat(arg, value());
            if (!(o.targetFps >= 0.0 && o.targetFps <= 1000.0))
                throw cli::UsageError("--target-fps expects 0 (off) to 1000 frames a second");
        }
        else if (arg == "--pause") o.pause = true;
        else if (arg == "--no-overlay") o.overlay = false;
        else if (arg == "--report-memory") o.reportMemory = true;
        else if (arg == "--script-resize") o.scriptResize = parseSizes(arg, value());
        else if (arg == "--script-drop") o.scriptDrop.push_back(value());
        else if (arg == "--script-key") o.scriptKeys.push_back(parseKey(arg, value()));
        else return shared.parse(arg, value);
        return true;
    });
    shared.finish();
    if (cli::forStillsOnly(o.scene.antiAliasing))
        throw cli::UsageError("--aa " + cli::nameOf(o.scene.antiAliasing) +
                              " is for stills (reflect-render); the viewer offers none, fxaa, msaa2, msaa4 and msaa8");
    return o;
}

}  // namespace viewer
