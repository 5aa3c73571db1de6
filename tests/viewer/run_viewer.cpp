#include "run_viewer.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "test_support.h"

namespace test {
namespace {

bool onPath(const std::string& program) {
    std::istringstream path(envOr("PATH", "/usr/bin:/bin"));
    std::string directory;
    while (std::getline(path, directory, ':'))
        if (!directory.empty() && access((std::filesystem::path(directory) / program).c_str(), X_OK) == 0) return true;
    return false;
}

// xvfb-run's arguments for the viewer with `arguments`, on a server with
// `serverOptions` besides the usual ones.
std::string underXvfb(const std::string& arguments, const std::string& serverOptions = "") {
    // Tests run in parallel, each in its own process: starting the search
    // for a free display at a number of its own keeps two xvfb-run from
    // racing for the same one. A 24-bit screen larger than any test window.
    const int server = 100 + int(getpid() % 800);
    return "-a -n " + std::to_string(server) + " -s '-screen 0 1600x1200x24 -nolisten tcp " + serverOptions + "' '" +
           viewerTool() + "' " + arguments;
}

}  // namespace

std::string viewerTool() { return REFLECT_VIEWER_TOOL; }

bool haveXvfb() { return onPath("xvfb-run") && onPath("xauth"); }

ToolResult runViewer(const std::string& arguments) { return runTool("xvfb-run", underXvfb(arguments)); }

ToolResult runViewerWithEnvironment(const std::string& variables, const std::string& arguments) {
    return runTool("env", variables + " xvfb-run " + underXvfb(arguments));
}

ToolResult runViewerIn(const std::filesystem::path& directory, const std::string& arguments) {
    return runTool("env", "-C '" + directory.string() + "' xvfb-run " + underXvfb(arguments));
}

ToolResult runViewerOnServer(const std::string& serverOptions, const std::string& arguments) {
    return runTool("xvfb-run", underXvfb(arguments, serverOptions));
}

ToolResult runViewerWithoutDisplay(const std::string& arguments) {
    return runTool("env", "-u DISPLAY -u WAYLAND_DISPLAY '" + viewerTool() + "' " + arguments);
}

}  // namespace test
