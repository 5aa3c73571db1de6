#pragma once
// --aa: how the tools smooth edges, and what each mode asks of the engine.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cli {

enum class AntiAliasing {
    None,
    Fxaa,   // the post pass's FXAA on a single-sampled frame
    Msaa2,  // multisampling, 2, 4 or 8 samples per pixel
    Msaa4,
    Msaa8,
    Ssaa2,  // supersampling, stills only: 2x2 (4x4) shaded samples per pixel,
    Ssaa4,  // rendered at 2 (4) times the width and height and box-filtered
};

struct AntiAliasingSetup {
    uint32_t samples = 1;        // multisampling of the main pass
    bool fxaa = false;           // the post pass filters the frame
    uint32_t supersampling = 1;  // the main pass draws this many times the width and height
};
AntiAliasingSetup setupOf(AntiAliasing mode);
bool forStillsOnly(AntiAliasing mode);  // supersampling: too slow for a window

// Names as the command line and the viewer's overlay spell them, in the
// order the modes are listed.
const std::vector<std::pair<std::string, AntiAliasing>>& antiAliasingNames();
std::string nameOf(AntiAliasing mode);

}  // namespace cli
