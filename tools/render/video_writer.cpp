#include "video_writer.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "common/cli_values.h"
#include "common/interrupts.h"
#include "reflect/base/error.h"
#include "reflect/base/fault_injection.h"

namespace fs = std::filesystem;

namespace {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(code, text, sizeof text);
    return text;
}

// A machine's failure (a full disk, a quota, an I/O error) is transient, as
// for images: a retry elsewhere or later may succeed.
[[noreturn]] void throwFileError(const fs::path& path, int error) {
    const std::string message = path.string() + ": cannot write: " + std::strerror(error);
    if (error == ENOSPC || error == EDQUOT || error == EIO) throw engine::TransientError(message);
    throw engine::Error(message);
}

// The file libavformat writes through: our descriptor, so that the file
// can be made without a name and named once complete, and so that a failed
// write keeps its errno.
struct FileSink {
    int fd = -1;
    int error = 0;  // the first failed write's errno
};

// FFmpeg 7 (libavformat 61) made the written bytes const.
#if LIBAVFORMAT_VERSION_INT >= AV_VERSION_INT(61, 0, 0)
using WrittenBytes = const uint8_t*;
#else
using WrittenBytes = uint8_t*;
#endif

int writeToSink(void* opaque, WrittenBytes data, int size) {
    FileSink& sink = *static_cast<FileSink*>(opaque);
    // As a full disk fails: part of the file written, then ENOSPC.
    if (engine::faultInjected(engine::Fault::WriteFull)) sink.error = ENOSPC;
    for (int done = 0; done < size && sink.error == 0;) {
        const ssize_t n = ::write(sink.fd, data + done, size_t(size - done));
        if (n < 0 && errno != EINTR) sink.error = errno;
        if (n > 0) done += int(n);
    }
    return sink.error != 0 ? AVERROR(sink.error) : size;
}

int64_t seekSink(void* opaque, int64_t offset, int whence) {
    const FileSink& sink = *static_cast<FileSink*>(opaque);
    if (whence == AVSEEK_SIZE) {
        struct stat status {};
        return ::fstat(sink.fd, &status) == 0 ? int64_t(status.st_size) : AVERROR(errno);
    }
    const off_t at = ::lseek(sink.fd, off_t(offset), whence & ~AVSEEK_FORCE);
    return at < 0 ? AVERROR(errno) : int64_t(at);
}

const char* muxerOf(VideoFormat format) {
    switch (format) {
        case VideoFormat::Mp4: return "mp4";
        case VideoFormat::Matroska: return "matroska";
        case VideoFormat::WebM: return "webm";
    }
    return "mp4";
}

// Debian's FFmpeg encodes H.264 with x264 and VP9 with libvpx; another
// build's own encoders of the same format are taken where those are missing.
const AVCodec* findEncoder(VideoFormat format) {
    if (format == VideoFormat::WebM) {
        const AVCodec* vp9 = avcodec_find_encoder_by_name("libvpx-vp9");
        return vp9 ? vp9 : avcodec_find_encoder(AV_CODEC_ID_VP9);
    }
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    return h264 ? h264 : avcodec_find_encoder(AV_CODEC_ID_H264);
}

// Near-transparent quality at a size a sequence's reviewers can pass
// around; a keyframe every second or so, to scrub through.
AVDictionary* encoderSettings(const AVCodec* encoder) {
    AVDictionary* settings = nullptr;
    const std::string name = encoder->name;
    if (name == "libx264") {
        av_dict_set(&settings, "preset", "medium", 0);
        av_dict_set(&settings, "crf", "18", 0);
    } else if (name == "libvpx-vp9") {
        av_dict_set(&settings, "crf", "24", 0);
        av_dict_set(&settings, "b", "0", 0);  // constant quality, no bit-rate cap
        av_dict_set(&settings, "deadline", "good", 0);
        av_dict_set(&settings, "cpu-used", "4", 0);
        av_dict_set(&settings, "row-mt", "1", 0);
    }
    return settings;
}

}  // namespace

VideoFormat videoFormatOf(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (extension == ".mp4") return VideoFormat::Mp4;
    if (extension == ".mkv") return VideoFormat::Matroska;
    if (extension == ".webm") return VideoFormat::WebM;
    throw cli::UsageError("--video " + path.string() + ": unknown video format (use .mp4, .mkv or .webm)");
}

struct VideoWriter::State {
    fs::path path;
    fs::path temporary;    // its name in the target's folder until the rename
    bool unnamed = false;  // made with O_TMPFILE, named `temporary` only once complete
    FileSink sink;
    AVFormatContext* format = nullptr;
    AVIOContext* io = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scale = nullptr;
    bool named = false;  // `temporary` exists on disk (and is removed on an interrupt)
    std::map<int64_t, int64_t> durations;  // by pts, of the frames in the encoder: it does not pass them on

    ~State() {
        sws_freeContext(scale);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (io) av_freep(&io->buffer);
        avio_context_free(&io);
        avformat_free_context(format);
        if (sink.fd >= 0) ::close(sink.fd);
        cli::removeOnInterrupt("");
        std::error_code ignored;
        if (named) fs::remove(temporary, ignored);
    }

    void setNamed(bool isNamed) {
        named = isNamed;
        cli::removeOnInterrupt(named ? temporary.c_str() : "");
    }

    // A failed libav call: the file's own error where a write failed.
    [[noreturn]] void fail(const std::string& doing, int code) const {
        if (sink.error != 0) throwFileError(path, sink.error);
        throw engine::Error(path.string() + ": cannot write: " + doing + ": " + avError(code));
    }

    void check(int code, const std::string& doing) const {
        if (code < 0) fail(doing, code);
    }

    // Every packet the encoder has ready, into the file.
    void drain() {
        for (;;) {
            const int received = avcodec_receive_packet(codec, packet);
            if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
            check(received, "encoding");
            if (const auto found = durations.find(packet->pts); found != durations.end()) {
                packet->duration = found->second;
                durations.erase(found);
            }
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            check(av_interleaved_write_frame(format, packet), "writing");
        }
    }
};

VideoWriter::VideoWriter(const fs::path& path, uint32_t width, uint32_t height, double fps)
    : state_(std::make_unique<State>()) {
    State& s = *state_;
    s.path = path;
    const VideoFormat videoFormat = videoFormatOf(path);
    // Its failures become our one-line errors; its chatter is not ours.
    av_log_set_level(AV_LOG_QUIET);
    const AVCodec* encoder = findEncoder(videoFormat);
    if (!encoder)
        throw engine::Error(path.string() + ": cannot write: this FFmpeg has no " +
                            (videoFormat == VideoFormat::WebM ? "VP9" : "H.264") + " encoder");

    const fs::path directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    // Unique beyond the process: a killed run's leftover (a pod's process is
    // often pid 1 every time) must not stand in the way of the next.
    const uint32_t salt = std::random_device{}();
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%08x", salt);
    s.temporary = directory / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" + suffix +
                               path.extension().string());
    // Naming it later goes through /proc/self/fd.
    if (::access("/proc/self/fd", X_OK) == 0)
        s.sink.fd = ::open(directory.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
    s.unnamed = s.sink.fd >= 0;
    if (!s.unnamed) {
        s.sink.fd = ::open(s.temporary.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (s.sink.fd >= 0) s.setNamed(true);
    }
    if (s.sink.fd < 0) throwFileError(path, errno);

    s.check(avformat_alloc_output_context2(&s.format, nullptr, muxerOf(videoFormat), nullptr), "the container");
    constexpr int kBufferBytes = 1 << 16;
    auto* buffer = static_cast<uint8_t*>(av_malloc(kBufferBytes));
    s.io = buffer ? avio_alloc_context(buffer, kBufferBytes, 1, &s.sink, nullptr, writeToSink, seekSink) : nullptr;
    if (!s.io) {
        av_free(buffer);
        throw std::bad_alloc();
    }
    s.format->pb = s.io;
    s.format->flags |= AVFMT_FLAG_CUSTOM_IO;

    s.codec = avcodec_alloc_context3(encoder);
    s.stream = avformat_new_stream(s.format, nullptr);
    s.frame = av_frame_alloc();
    s.packet = av_packet_alloc();
    if (!s.codec || !s.stream || !s.frame || !s.packet) throw std::bad_alloc();
    const AVRational rate = av_d2q(fps, 1 << 20);
    s.codec->width = int(width);
    s.codec->height = int(height);
    s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    s.codec->time_base = av_inv_q(rate);
    s.codec->framerate = rate;
    s.codec->gop_size = std::max(1, int(std::lround(fps)));
    s.codec->color_range = AVCOL_RANGE_MPEG;
    s.codec->colorspace = AVCOL_SPC_BT709;
    s.codec->color_primaries = AVCOL_PRI_BT709;
    s.codec->color_trc = AVCOL_TRC_IEC61966_2_1;  // the frames are sRGB-encoded
    // One thread: the encoder runs beside the renderer, which has the cores.
    s.codec->thread_count = 1;
    if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* settings = encoderSettings(encoder);
    const int opened = avcodec_open2(s.codec, encoder, &settings);
    av_dict_free(&settings);
    s.check(opened, std::string("opening the ") + encoder->name + " encoder");
    s.check(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "the stream");
    s.stream->time_base = s.codec->time_base;
    s.stream->avg_frame_rate = rate;
    s.check(avformat_write_header(s.format, nullptr), "the header");

    s.frame->format = AV_PIX_FMT_YUV420P;
    s.frame->width = int(width);
    s.frame->height = int(height);
    s.check(av_frame_get_buffer(s.frame, 0), "a frame");
    // Full-range sRGB bytes to BT.709 limited-range YUV, chroma filtered
    // from every pixel rather than sampled.
    s.scale = sws_getContext(int(width), int(height), AV_PIX_FMT_RGBA, int(width), int(height), AV_PIX_FMT_YUV420P,
                             SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr);
    if (!s.scale) throw engine::Error(path.string() + ": cannot write: no RGB to YUV conversion");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(s.scale, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
}

VideoWriter::~VideoWriter() = default;

const char* VideoWriter::encoderName() const { return state_->codec->codec->name; }

void VideoWriter::write(const engine::Pixels& pixels, int64_t tick, int64_t durationTicks) {
    State& s = *state_;
    s.check(av_frame_make_writable(s.frame), "a frame");
    const uint8_t* const source[1] = {pixels.rgba.data()};
    const int stride[1] = {int(pixels.width * 4)};
    sws_scale(s.scale, source, stride, 0, int(pixels.height), s.frame->data, s.frame->linesize);
    s.frame->pts = tick;
    s.durations[tick] = durationTicks;
    s.check(avcodec_send_frame(s.codec, s.frame), "encoding");
    s.drain();
}

void VideoWriter::finish() {
    State& s = *state_;
    s.check(avcodec_send_frame(s.codec, nullptr), "encoding");
    s.drain();
    s.check(av_write_trailer(s.format), "the index");
    avio_flush(s.io);
    if (s.sink.error != 0) throwFileError(s.path, s.sink.error);
    // On disk before it takes the target's name, as images are.
    if (::fsync(s.sink.fd) != 0) throwFileError(s.path, errno);
    if (s.unnamed) {
        const std::string self = "/proc/self/fd/" + std::to_string(s.sink.fd);
        if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, s.temporary.c_str(), AT_SYMLINK_FOLLOW) != 0)
            throwFileError(s.path, errno);
        s.setNamed(true);
    }
    std::error_code error;
    fs::rename(s.temporary, s.path, error);
    if (error) throw engine::Error(s.path.string() + ": cannot write: " + error.message());
    s.setNamed(false);
}
