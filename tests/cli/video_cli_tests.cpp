// reflect-render --video: a sequence as one video, decoded here with
// FFmpeg's libraries and held against the same frames written as images.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include "reflect/image/image_difference.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

test::ToolResult render(const std::string& arguments) { return test::runTool(REFLECT_RENDER_TOOL, arguments); }

const std::string kSmall = " --width 96 --height 54 --aa none";

struct DecodedVideo {
    std::string codec;
    AVColorSpace colorspace = AVCOL_SPC_UNSPECIFIED;
    AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
    double durationSeconds = 0.0;  // the container's: up to the end of the last frame
    std::vector<double> seconds;  // each frame's presentation time
    std::vector<engine::Pixels> frames;
};

// Every frame of the file's one video stream, back to 8-bit RGBA through
// the BT.709 limited-range matrix the file is tagged with.
DecodedVideo decode(const fs::path& path) {
    DecodedVideo video;
    AVFormatContext* format = nullptr;
    if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
        ADD_FAILURE() << path << ": not a video libavformat can open";
        return video;
    }
    avformat_find_stream_info(format, nullptr);
    video.durationSeconds = double(format->duration) / AV_TIME_BASE;
    EXPECT_EQ(format->nb_streams, 1u);
    const AVStream* stream = format->streams[0];
    const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
    AVCodecContext* codec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(codec, stream->codecpar);
    EXPECT_EQ(avcodec_open2(codec, decoder, nullptr), 0);
    video.codec = decoder->name;
    video.colorspace = stream->codecpar->color_space;
    video.range = stream->codecpar->color_range;
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    SwsContext* scale = nullptr;
    const auto receive = [&] {
        while (avcodec_receive_frame(codec, frame) == 0) {
            engine::Pixels pixels;
            pixels.width = uint32_t(frame->width);
            pixels.height = uint32_t(frame->height);
            pixels.rgba.resize(size_t(pixels.width) * pixels.height * 4);
            scale = sws_getCachedContext(
                scale, frame->width, frame->height, AVPixelFormat(frame->format), frame->width, frame->height,
                AV_PIX_FMT_RGBA, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
            const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
            sws_setColorspaceDetails(scale, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
            uint8_t* out[1] = {pixels.rgba.data()};
            const int stride[1] = {frame->width * 4};
            sws_scale(scale, frame->data, frame->linesize, 0, frame->height, out, stride);
            video.seconds.push_back(double(frame->best_effort_timestamp) * av_q2d(stream->time_base));
            video.frames.push_back(std::move(pixels));
        }
    };
    while (av_read_frame(format, packet) >= 0) {
        avcodec_send_packet(codec, packet);
        av_packet_unref(packet);
        receive();
    }
    avcodec_send_packet(codec, nullptr);
    receive();
    sws_freeContext(scale);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    return video;
}

// The video against the images of the same frames: each decoded frame at
// its time, close to its own image, and closer to it than to the one before.
void expectFramesMatch(const DecodedVideo& video, const std::vector<fs::path>& images, double fps,
                       const std::vector<int>& ticks) {
    ASSERT_EQ(video.frames.size(), images.size());
    for (size_t i = 0; i < images.size(); ++i) {
        EXPECT_NEAR(video.seconds[i], double(ticks[i]) / fps, 1e-3) << "frame " << i;
        const engine::Pixels image = engine::readImage(images[i]);
        ASSERT_EQ(video.frames[i].width, image.width);
        ASSERT_EQ(video.frames[i].height, image.height);
        const engine::ImageDifference own = engine::compareImages(video.frames[i], image, 32);
        // Lossy coding and 4:2:0 chroma blur detail on an image this small,
        // but shift no colour: a wrong matrix or range would show here.
        EXPECT_LT(own.meanAbsoluteError, 6.0) << images[i];
        for (int c = 0; c < 3; ++c) {
            double bias = 0.0;
            for (size_t p = 0; p < image.rgba.size(); p += 4)
                bias += double(video.frames[i].rgba[p + c]) - double(image.rgba[p + c]);
            EXPECT_LT(std::abs(bias / double(image.rgba.size() / 4)), 0.5) << images[i] << " channel " << c;
        }
        if (i > 0) {
            const engine::ImageDifference previous =
                engine::compareImages(video.frames[i], engine::readImage(images[i - 1]), 32);
            EXPECT_LT(own.meanAbsoluteError, previous.meanAbsoluteError) << images[i] << " is out of order";
        }
    }
}

}  // namespace

TEST(VideoCli, Mp4AndWebMHoldEveryFrameAtItsTime) {
    const fs::path dir = test::outputDir("cli_video");
    // A quarter of the default scene's orbit in 12 frames: every frame moves.
    const std::string frames = " --frames 0-11 --fps 6";
    for (const char* file : {"v.mp4", "v.webm"}) {
        const test::ToolResult result =
            render(frames + " -o " + quoted(dir / "f{frame:02}.png") + " --video " + quoted(dir / file) + kSmall);
        ASSERT_EQ(result.exitCode, 0) << result.err;
        const DecodedVideo video = decode(dir / file);
        EXPECT_EQ(video.codec, std::string(file) == "v.mp4" ? "h264" : "vp9");
        EXPECT_EQ(video.colorspace, AVCOL_SPC_BT709) << file;
        EXPECT_EQ(video.range, AVCOL_RANGE_MPEG) << file;
        std::vector<fs::path> images;
        std::vector<int> ticks;
        for (int n = 0; n < 12; ++n) {
            images.push_back(dir / ((n < 10 ? "f0" : "f") + std::to_string(n) + ".png"));
            ticks.push_back(n);
        }
        expectFramesMatch(video, images, 6.0, ticks);
        EXPECT_NEAR(video.durationSeconds, 2.0, 0.02) << file << ": twelve frames at 6 a second";
    }
    // Every second frame: each shown at its own time, from the first's.
    ASSERT_EQ(render(" --frames 4-10:2 --fps 6 -o " + quoted(dir / "s{frame}.png") + " --video " +
                     quoted(dir / "steps.mkv") + kSmall)
                  .exitCode,
              0);
    expectFramesMatch(decode(dir / "steps.mkv"), {dir / "s4.png", dir / "s6.png", dir / "s8.png", dir / "s10.png"}, 6.0,
                      {0, 2, 4, 6});
    // --video alone writes no images.
    ASSERT_EQ(render(" --frames 0-2 --video " + quoted(dir / "only.mp4") + kSmall + " --validate").exitCode, 0);
    EXPECT_EQ(decode(dir / "only.mp4").frames.size(), 3u);
    EXPECT_FALSE(fs::exists("default_0000.png"));
}

TEST(VideoCli, WhatAVideoCannotHoldIsAUsageError) {
    const fs::path dir = test::outputDir("cli_video_refusals");
    const std::string video = " --video " + quoted(dir / "v.mp4");
    for (const std::string& bad : {video,                                             // one image is not a video
                                   " --frames 0-2" + video + " --skip-existing",      // frames left out
                                   " --frames 3,1,2" + video,                         // not in order
                                   " --frames 0-2 --video " + quoted(dir / "v.avi"),  // not a format it writes
                                   " --frames 0-2 --video " + quoted(dir / "v{frame}.mp4"),
                                   " --frames 0-2 --width 95" + video}) {  // 4:2:0 needs even sizes
        const test::ToolResult refused = render(bad);
        EXPECT_EQ(refused.exitCode, 2) << bad << "\n" << refused.err;
        EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

// A full disk while the video is written: exit 4 (retry), and no file, not
// even a partial one.
TEST(VideoCli, AFullDiskLeavesNothingAndExitsFour) {
    const fs::path dir = test::outputDir("cli_video_full");
    const test::ToolResult full =
        test::runTool("env", "REFLECT_INJECT_FAULT=write-full " + quoted(REFLECT_RENDER_TOOL) +
                                 " --frames 0-2 --video " + quoted(dir / "v.mp4") + kSmall);
    EXPECT_EQ(full.exitCode, 4) << full.err;
    EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    EXPECT_TRUE(fs::is_empty(dir));
}
