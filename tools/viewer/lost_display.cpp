#include "lost_display.h"

#include <cstdio>
#include <unistd.h>

#include <X11/Xlib.h>

namespace viewer {
namespace {

// Xlib ends the process itself if this returns.
int onLostDisplay(Display* display) {
    std::fflush(stdout);
    std::fprintf(stderr, "reflect-viewer: the window was lost: the connection to X display %s broke\n",
                 display ? DisplayString(display) : "?");
    _exit(1);
}

}  // namespace

void endQuietlyOnLostDisplay() { XSetIOErrorHandler(onLostDisplay); }

}  // namespace viewer
