#pragma once
// The viewer from start to exit: window, device, scene, then the frame loop
// until the window closes or --frames have been drawn.

#include "viewer_options.h"

namespace viewer {

// The process's exit code: 0, or 3 when --validate saw validation messages.
// Errors are thrown as engine::Error (one line).
int runViewer(const ViewerOptions& options);

}  // namespace viewer
