// viewer: a glTF scene in a window, live, through the renderer the headless
// render tool uses.

#include <cstdio>
#include <exception>

#include "viewer_app.h"
#include "viewer_options.h"

int main(int argc, char** argv) {
    viewer::ViewerOptions options;
    try {
        options = viewer::parseViewerOptions(argc, argv);
    } catch (const cli::UsageError& e) {
        std::fprintf(stderr, "reflect-viewer: %s\n", e.what());
        return 2;
    }
    if (options.help) {
        std::fputs(viewer::viewerUsageText().c_str(), stdout);
        return 0;
    }
    if (options.version) {
        std::printf("reflect-viewer %s\n", REFLECT_VERSION);
        return 0;
    }
    try {
        return viewer::runViewer(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "reflect-viewer: %s\n", e.what());
        return 1;
    }
}
