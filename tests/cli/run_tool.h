#pragma once
// Runs a program of ours as a user would, capturing what it prints, and
// what tests of programs need around that.

#include <filesystem>
#include <string>

namespace test {

struct ToolResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// `arguments` is passed to the shell as is (quote paths with spaces).
ToolResult runTool(const std::string& program, const std::string& arguments);

// `path` in single quotes, for the shell.
std::string quoted(const std::filesystem::path& path);
// The file's bytes; empty when it cannot be read.
std::string readFile(const std::filesystem::path& path);

}  // namespace test
