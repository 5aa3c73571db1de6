// Sequences from reflect-render (--frames, --fps, output patterns,
// --skip-existing, --progress): their frame lists and file names, and the
// rule that makes chunks possible: frame n is the same file whether it is
// rendered alone, in any chunk, or in the whole sequence.

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/cli_values.h"
#include "common/frame_list.h"
#include "common/output_pattern.h"
#include "gltf_files.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

test::ToolResult render(const std::string& arguments) { return test::runTool(REFLECT_RENDER_TOOL, arguments); }

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

const std::string kSmall = " --width 96 --height 54 --aa none";

struct ProbeFaces {
    uint64_t captured = 0, shown = 0;
};

// From a sequence's summary line: "... | probe faces captured N of M".
ProbeFaces probeFacesOf(const std::string& out) {
    std::smatch match;
    if (!std::regex_search(out, match, std::regex("probe faces captured ([0-9]+) of ([0-9]+)"))) {
        ADD_FAILURE() << "no probe count in: " << out;
        return {};
    }
    return {std::stoull(match[1]), std::stoull(match[2])};
}

}  // namespace

TEST(FrameList, RangesStepsAndListsInTheirOrderEachFrameOnce) {
    EXPECT_EQ(cli::parseFrameList("7"), (std::vector<uint32_t>{7}));
    EXPECT_EQ(cli::parseFrameList("1-5"), (std::vector<uint32_t>{1, 2, 3, 4, 5}));
    EXPECT_EQ(cli::parseFrameList("1-10:4"), (std::vector<uint32_t>{1, 5, 9}));
    EXPECT_EQ(cli::parseFrameList("1-3,35,40-42"), (std::vector<uint32_t>{1, 2, 3, 35, 40, 41, 42}));
    EXPECT_EQ(cli::parseFrameList("5,1-3,2"), (std::vector<uint32_t>{5, 1, 2, 3}));
    EXPECT_EQ(cli::parseFrameList("0-0"), (std::vector<uint32_t>{0}));
}

TEST(FrameList, WhatIsNoFrameListIsAUsageErrorSayingWhy) {
    for (const char* spec :
         {"", "a", "5-1", "1-3:0", "1--2", "1,", ",1", "-3", "1-3:", "1.5", "99999999999", "0-20000000"}) {
        try {
            cli::parseFrameList(spec);
            ADD_FAILURE() << "accepted '" << spec << "'";
        } catch (const cli::UsageError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("--frames ", 0), 0u) << e.what();
        }
    }
    EXPECT_THROW(cli::parseFrameList("0-1000000"), cli::UsageError) << "a million and one frames";
}

TEST(OutputPattern, PlaceholdersAreFilledAndOthersRefused) {
    const cli::OutputNames names{42, "helmet", "camera1"};
    EXPECT_EQ(cli::expandOutputPattern("out/{scene}_{camera}_{frame:04}.png", names), "out/helmet_camera1_0042.png");
    EXPECT_EQ(cli::expandOutputPattern("{frame}.png", names), "42.png");
    EXPECT_EQ(cli::expandOutputPattern("{frame:01}.png", names), "42.png");
    EXPECT_EQ(cli::expandOutputPattern("plain.png", names), "plain.png");
    EXPECT_TRUE(cli::namesPlaceholder("a{frame:06}.png", "frame"));
    EXPECT_FALSE(cli::namesPlaceholder("a{scene}.png", "frame"));
    for (const char* bad : {"{frames}.png", "{frame:4}.png", "{frame:004}.png", "{scene:02}.png", "{.png", "{}.png"})
        EXPECT_THROW(cli::checkOutputPattern("--output", bad), cli::UsageError) << bad;
}

// The default scene animated over 12 frames at 24 fps: rendered whole, then
// in three uneven chunks into another folder, and frame 7 alone through
// --time 7/24. Every file is the same.
TEST(SequenceCli, EachFrameIsTheSameWholeInChunksAndAlone) {
    const fs::path whole = test::outputDir("sequence_whole"), chunks = test::outputDir("sequence_chunks");
    const test::ToolResult sequence =
        render("--frames 0-11 --fps 24 -o " + quoted(whole / "f_{frame:02}.png") + kSmall + " --validate");
    ASSERT_EQ(sequence.exitCode, 0) << sequence.err;
    EXPECT_NE(sequence.out.find("12 frame(s) rendered, 0 skipped"), std::string::npos) << sequence.out;
    EXPECT_EQ(lineCount(sequence.err), 12u) << "a progress line a frame: " << sequence.err;
    for (const char* chunk : {"0-4", "5-6", "7-11"}) {
        const test::ToolResult part =
            render(std::string("--frames ") + chunk + " --fps 24 -o " + quoted(chunks / "f_{frame:02}.png") + kSmall);
        ASSERT_EQ(part.exitCode, 0) << part.err;
    }
    std::vector<std::string> frames;
    for (int frame = 0; frame < 12; ++frame) {
        const std::string name = (frame < 10 ? "f_0" : "f_") + std::to_string(frame) + ".png";
        const std::string bytes = test::readFile(whole / name);
        ASSERT_FALSE(bytes.empty()) << name;
        EXPECT_EQ(bytes, test::readFile(chunks / name)) << name << " differs between the whole run and its chunk";
        frames.push_back(bytes);
    }
    EXPECT_NE(frames[0], frames[11]) << "the animation should move over half a second";
    // The whole run reused the probe faces that saw nothing move (the chunks
    // captured theirs afresh at their first frame), and its files are the same.
    const ProbeFaces faces = probeFacesOf(sequence.out);
    EXPECT_EQ(faces.shown, 12u * 12u) << "two probes, six faces, twelve frames";
    EXPECT_GE(faces.captured, 12u);
    EXPECT_LT(faces.captured, faces.shown) << "some faces see nothing move";
    const test::ToolResult alone = render("--time 0.2916666666666667 -o " + quoted(chunks / "alone.png") + kSmall);
    ASSERT_EQ(alone.exitCode, 0) << alone.err;
    EXPECT_EQ(test::readFile(chunks / "alone.png"), frames[7]) << "--time 7/24 differs from frame 7";
}

// Three mirrors that never move: their probes are captured at the first
// frame and never again, and every frame is the same.
TEST(SequenceCli, ProbesOfAStillSceneAreCapturedOnce) {
    const fs::path dir = test::outputDir("sequence_still_probes");
    const fs::path scene = test::writeGltf(dir, "mirrors", test::mirrorTrianglesGltf(3));
    const test::ToolResult sequence =
        render(quoted(scene) + " --frames 0-4 -o " + quoted(dir / "{frame}.png") + kSmall);
    ASSERT_EQ(sequence.exitCode, 0) << sequence.err;
    const ProbeFaces faces = probeFacesOf(sequence.out);
    EXPECT_EQ(faces.shown, 5u * 3u * 6u);
    EXPECT_EQ(faces.captured, 3u * 6u) << "each face once";
    EXPECT_EQ(test::readFile(dir / "0.png"), test::readFile(dir / "4.png"));
}

TEST(SequenceCli, SkipExistingRendersOnlyWhatIsMissingAndJsonProgressSaysSo) {
    const fs::path dir = test::outputDir("sequence_skip");
    ASSERT_EQ(render("--frames 1,3 -o " + quoted(dir / "{scene}-{frame}.png") + kSmall).exitCode, 0);
    const std::string first = test::readFile(dir / "default-1.png");
    const test::ToolResult again =
        render("--frames 1-3 --skip-existing --progress json -o " + quoted(dir / "{scene}-{frame}.png") + kSmall);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("1 frame(s) rendered, 2 skipped"), std::string::npos) << again.out;
    const std::regex line(
        R"(\{"frame":(\d+),"time":[0-9.]+,"output":"[^"]*default-\d\.png","skipped":(true|false),"done":(\d),)"
        R"("total":3,"elapsed_s":[0-9.]+,"eta_s":(null|[0-9.]+)\})");
    std::vector<std::string> skipped;
    size_t lines = 0;
    for (auto it = std::sregex_iterator(again.err.begin(), again.err.end(), line); it != std::sregex_iterator(); ++it) {
        ++lines;
        if ((*it)[2] == "true") skipped.push_back((*it)[1]);
    }
    EXPECT_EQ(lines, 3u) << again.err;
    EXPECT_EQ(lineCount(again.err), 3u) << again.err;
    EXPECT_EQ(skipped, (std::vector<std::string>{"1", "3"})) << again.err;
    EXPECT_EQ(test::readFile(dir / "default-1.png"), first);
    EXPECT_TRUE(fs::exists(dir / "default-2.png"));
}

TEST(SequenceCli, OptionsThatCannotMakeASequenceAreUsageErrors) {
    for (const char* args :
         {"--frames 1-3 -o same.png", "-o f{frame}.png", "--fps 24", "--progress json", "--frames 1-3 --time 1",
          "--frames 3-1", "--frames 1-3 --raytrace", "--frames 1 --dump-probe p.png",
          "--frames 1 -o {frame}{bogus}.png", "--fps 0 --frames 1", "--frames 1 --progress xml", "--skip-existing"}) {
        const test::ToolResult result = render(args);
        EXPECT_EQ(result.exitCode, 2) << args << ": " << result.err;
        EXPECT_EQ(lineCount(result.err), 1u) << args << ": " << result.err;
        EXPECT_EQ(result.err.rfind("reflect-render: ", 0), 0u) << args << ": " << result.err;
    }
}

// What a scheduler acts on: 1 do not retry (the input), 4 retry (the machine).
TEST(SequenceCli, ExitStatusSaysWhetherARetryCanHelp) {
    const fs::path dir = test::outputDir("sequence_exit");
    const test::ToolResult full =
        test::runTool("env", "REFLECT_INJECT_FAULT=write-full " + quoted(REFLECT_RENDER_TOOL) + " --frames 1-2 -o " +
                                 quoted(dir / "f{frame}.png") + kSmall);
    EXPECT_EQ(full.exitCode, 4) << full.err;
    EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    EXPECT_TRUE(fs::is_empty(dir)) << "nothing half-written, no temporary file";
    const test::ToolResult missing =
        render("--frames 1-2 " + quoted(dir / "missing.gltf") + " -o " + quoted(dir / "g{frame}.png") + kSmall);
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    const test::ToolResult help = render("--help");
    EXPECT_NE(help.out.find("4 a failure of the machine"), std::string::npos) << help.out;
}

// Interrupted while it renders and writes frames: the frames written so far
// stay, and no temporary file is left of the one being written.
TEST(SequenceCli, AnInterruptedSequenceLeavesItsWrittenFramesAndNoTemporaryFile) {
    const fs::path dir = test::outputDir("sequence_interrupted");
    const std::string command = test::quoted(REFLECT_RENDER_TOOL) + " --frames 0-999 --width 1920 --height 1080 -o " +
                                quoted(dir / "f{frame:04}.png") + " & pid=$!; sleep 4; kill -INT $pid; wait $pid";
    const test::ToolResult result = test::runTool("sh", "-c " + test::quoted(command));
    EXPECT_EQ(result.exitCode, 130) << result.err;
    EXPECT_NE(result.err.find("reflect-render: interrupted (SIGINT)"), std::string::npos) << result.err;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(std::regex_match(name, std::regex(R"(f\d{4}\.png)"))) << "left behind: " << name;
        EXPECT_FALSE(engine::readImage(entry.path()).rgba.empty()) << name;
    }
}
