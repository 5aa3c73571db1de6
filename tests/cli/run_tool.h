#pragma once
// Runs a program of ours as a user would, capturing what it prints.

#include <string>

namespace test {

struct ToolResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// `arguments` is passed to the shell as is (quote paths with spaces).
ToolResult runTool(const std::string& program, const std::string& arguments);

}  // namespace test
