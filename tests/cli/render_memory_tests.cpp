// The render tool's peak resident memory, as the kernel counts it for the
// child (wait4's ru_maxrss): on lavapipe that is every texture, target and
// staging buffer too. The ceilings are generous, well above what the tool
// takes today, so that noise passes and a doubling does not.

#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "test_support.h"

namespace {

namespace fs = std::filesystem;

struct MeasuredRun {
    int exitCode = -1;
    long peakMiB = 0;
};

// Runs the tool directly (no shell, whose memory would be counted instead).
MeasuredRun runMeasured(const std::vector<std::string>& arguments) {
    std::vector<char*> argv;
    std::string program = REFLECT_RENDER_TOOL;
    argv.push_back(program.data());
    std::vector<std::string> copies = arguments;
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t child = fork();
    if (child == 0) {
        execv(argv[0], argv.data());
        _exit(127);
    }
    MeasuredRun run;
    int status = 0;
    rusage usage{};
    if (child < 0 || wait4(child, &status, 0, &usage) != child) return run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    run.peakMiB = usage.ru_maxrss / 1024;  // kilobytes on Linux
    return run;
}

TEST(RenderMemory, DefaultScenePeakStaysUnderItsCeiling) {
    if (test::kSanitizedBuild) GTEST_SKIP() << "the ceilings are an unsanitized build's (ASan doubles memory)";
    // About 245 MiB (1280x720, the default size), of which some 60 MiB is
    // LLVM and lavapipe and some 30 MiB the fifteen pipelines specialised
    // for the scene's material variants (seven for the probe faces, eight
    // for the main pass).
    constexpr long kCeilingMiB = 290;
    const fs::path out = test::outputDir("render_memory_default") / "default.png";
    const MeasuredRun run = runMeasured({"-o", out.string()});
    ASSERT_EQ(run.exitCode, 0);
    EXPECT_LT(run.peakMiB, kCeilingMiB) << "peak resident memory " << run.peakMiB << " MiB";
    EXPECT_GT(run.peakMiB, 0);
}

TEST(RenderMemory, DamagedHelmetPeakStaysUnderItsCeiling) {
    if (test::kSanitizedBuild) GTEST_SKIP() << "the ceilings are an unsanitized build's (ASan doubles memory)";
    const fs::path helmet = test::sharedAssetsDir() / "models" / "DamagedHelmet" / "DamagedHelmet.gltf";
    const fs::path panorama = test::sharedAssetsDir() / "environments" / "footprint_court.jpg";
    if (!fs::exists(helmet) || !fs::exists(panorama))
        GTEST_SKIP() << "shared assets not found at " << test::sharedAssetsDir() << ": skipping the helmet";
    // About 285 MiB: five 2048x2048 textures with their mip chains are
    // 107 MiB of it, the 4x multisampled target 32 MiB.
    constexpr long kCeilingMiB = 340;
    const fs::path out = test::outputDir("render_memory_helmet") / "helmet.png";
    const MeasuredRun run = runMeasured({helmet.string(), "--env", panorama.string(), "-o", out.string()});
    ASSERT_EQ(run.exitCode, 0);
    EXPECT_LT(run.peakMiB, kCeilingMiB) << "peak resident memory " << run.peakMiB << " MiB";
}

}  // namespace
