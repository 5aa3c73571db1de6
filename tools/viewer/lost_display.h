#pragma once
// When the X server goes away (killed, or its connection broken), Xlib's
// default handler prints its own line and calls exit(), which runs static
// destructors while the Vulkan driver's threads still use the window. This
// one says so in the viewer's words and ends the process at once.

namespace viewer {

// Installs the handler for every X display of the process.
void endQuietlyOnLostDisplay();

}  // namespace viewer
