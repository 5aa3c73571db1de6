#pragma once
// Running the viewer as a test would: in a window on a private Xvfb server
// (xvfb-run), on lavapipe, with its output captured.

#include <filesystem>
#include <string>

#include "run_tool.h"

namespace test {

// Whether xvfb-run (and the xauth it needs) are installed.
bool haveXvfb();
// `arguments` go to the viewer as they are (quote paths with spaces).
ToolResult runViewer(const std::string& arguments);
// The same with environment variables `variables` ("NAME=VALUE ...").
ToolResult runViewerWithEnvironment(const std::string& variables, const std::string& arguments);
// The same, in `directory` (where key screenshots, viewer-N.png, go).
ToolResult runViewerIn(const std::filesystem::path& directory, const std::string& arguments);
// The same on an Xvfb started with `serverOptions` as well (such as
// "-extension MIT-SHM", which turns that extension off).
ToolResult runViewerOnServer(const std::string& serverOptions, const std::string& arguments);
// Without a display: for what must fail before a window is opened.
ToolResult runViewerWithoutDisplay(const std::string& arguments);
std::string viewerTool();

}  // namespace test

#define REQUIRE_XVFB()                                                                                    \
    do {                                                                                                  \
        if (!::test::haveXvfb())                                                                          \
            GTEST_SKIP() << "xvfb-run or xauth is not installed (Debian: xvfb, xauth); the viewer needs a " \
                            "display to run";                                                             \
    } while (false)
