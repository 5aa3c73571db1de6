// Faults injected into a render (REFLECT_INJECT_FAULT, base/fault_injection.h)
// and signals during one: each ends with one line naming what failed and a
// non-zero exit, leaves no temporary file, and never replaces an existing
// output with a broken one.

#include <csignal>
#include <sys/stat.h>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kOld = "the previous render";

// A folder holding out.png with kOld in it.
fs::path folderWithOldOutput(const std::string& name) {
    const fs::path dir = test::outputDir(name);
    std::ofstream(dir / "out.png") << kOld;
    return dir;
}

size_t filesIn(const fs::path& dir) {
    size_t count = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++count;
    return count;
}

test::ToolResult renderWithFault(const fs::path& dir, const std::string& fault) {
    return test::runTool("env", "REFLECT_INJECT_FAULT=" + fault + " " + test::quoted(REFLECT_RENDER_TOOL) + " -o " +
                                    test::quoted(dir / "out.png") + " --width 64 --height 48");
}

// `exitCode`: 1 for what the input causes, 4 for what the machine does
// (retrying may help).
void expectCleanFailure(const test::ToolResult& result, const fs::path& dir, const std::string& what, int exitCode) {
    EXPECT_EQ(result.exitCode, exitCode) << what << ": " << result.err;
    EXPECT_EQ(result.err.rfind("reflect-render: ", 0), 0u) << what << ": " << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << what << ": " << result.err;
    EXPECT_EQ(test::readFile(dir / "out.png"), kOld) << what;
    EXPECT_EQ(filesIn(dir), 1u) << what << ": a temporary file was left";
}

}  // namespace

TEST(FaultsCli, EachDeviceMemoryAllocationFailingInTurnEndsCleanly) {
    // The N-th allocation fails, for N = 1, 2, ... until a render makes
    // fewer than N: it then succeeds, and replaces the old output.
    const fs::path dir = folderWithOldOutput("cli_fault_device_memory");
    int failed = 0;
    for (int n = 1; n <= 64; ++n) {
        const test::ToolResult result = renderWithFault(dir, "device-memory:" + std::to_string(n));
        if (result.exitCode == 0) break;
        expectCleanFailure(result, dir, "allocation " + std::to_string(n), 4);
        EXPECT_NE(result.err.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << result.err;
        ++failed;
    }
    EXPECT_GE(failed, 3) << "a render allocates its device memory in several blocks";
    EXPECT_NE(test::readFile(dir / "out.png"), kOld) << "the render past the last allocation should succeed";
}

TEST(FaultsCli, AFailedImageDecodeNamesTheImage) {
    const fs::path dir = folderWithOldOutput("cli_fault_decode");
    const test::ToolResult result = renderWithFault(dir, "image-decode");
    expectCleanFailure(result, dir, "image decode", 1);
    EXPECT_NE(result.err.find("image 0"), std::string::npos) << result.err;
}

TEST(FaultsCli, AFullDiskKeepsTheOldOutput) {
    const fs::path dir = folderWithOldOutput("cli_fault_full");
    const test::ToolResult result = renderWithFault(dir, "write-full");
    expectCleanFailure(result, dir, "full disk", 4);
    EXPECT_NE(result.err.find("No space left on device"), std::string::npos) << result.err;
}

// The rename that replaces an output would replace a FIFO or a device with
// a file: such a target is refused before anything is rendered.
TEST(FaultsCli, AnOutputThatIsNoRegularFileIsRefusedAndKept) {
    const fs::path dir = test::outputDir("cli_fault_not_regular");
    const fs::path fifo = dir / "out.png";
    const fs::path folder = dir / "folder.png";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    fs::create_directory(folder);
    for (const fs::path& target : {fifo, folder}) {
        const test::ToolResult result =
            test::runTool(REFLECT_RENDER_TOOL, "-o " + test::quoted(target) + " --width 16 --height 16");
        EXPECT_EQ(result.exitCode, 1) << result.err;
        EXPECT_NE(result.err.find(target.string() + ": cannot write: it exists and is not a regular file"),
                  std::string::npos)
            << result.err;
        EXPECT_EQ(result.out, "") << "nothing is rendered";
    }
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(filesIn(dir), 2u);
}

TEST(FaultsCli, SigintAndSigtermEndWithOneLineAndNoFile) {
    for (const int signal : {SIGINT, SIGTERM}) {
        const fs::path dir = folderWithOldOutput("cli_fault_signal_" + std::to_string(signal));
        // A render of a few seconds, signalled while it works.
        const std::string command = test::quoted(REFLECT_RENDER_TOOL) + " -o " + test::quoted(dir / "out.png") +
                                    " --width 3840 --height 2160 & pid=$!; sleep 0.7; kill -" + std::to_string(signal) +
                                    " $pid; wait $pid";
        const test::ToolResult result = test::runTool("sh", "-c " + test::quoted(command));
        EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
        EXPECT_EQ(result.err, signal == SIGINT ? "reflect-render: interrupted (SIGINT)\n"
                                               : "reflect-render: terminated (SIGTERM)\n");
        EXPECT_EQ(test::readFile(dir / "out.png"), kOld);
        EXPECT_EQ(filesIn(dir), 1u);
    }
}
