#pragma once
// --video: a sequence's frames as one video file, through FFmpeg's libraries
// (libavformat, libavcodec, libswscale): H.264 in .mp4 or .mkv, VP9 in
// .webm, 4:2:0 BT.709 limited range, tagged as such. Written without a name
// until complete, then renamed over the target, as images are.

#include <cstdint>
#include <filesystem>
#include <memory>

#include "reflect/image/image_io.h"

enum class VideoFormat { Mp4, Matroska, WebM };

// Throws cli::UsageError for an extension other than .mp4, .mkv or .webm.
VideoFormat videoFormatOf(const std::filesystem::path& path);

class VideoWriter {
public:
    // Frames of width x height (both even), `fps` ticks a second. Throws
    // engine::Error when the file cannot be created or no encoder is found.
    VideoWriter(const std::filesystem::path& path, uint32_t width, uint32_t height, double fps);
    ~VideoWriter();  // without finish(), leaves nothing on disk
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // Appends a frame shown from `tick` for `durationTicks`, in 1 / fps
    // seconds from the video's start (ticks increase frame to frame). A full
    // disk throws engine::TransientError, as writeImage does.
    void write(const engine::Pixels& frame, int64_t tick, int64_t durationTicks);
    // Drains the encoder, writes the container's index and names the file.
    void finish();

    const char* encoderName() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};
