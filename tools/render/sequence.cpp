#include "sequence.h"

#include <chrono>
#include <cstdio>
#include <future>
#include <optional>
#include <string>

#include "common/tool_io.h"
#include "reflect/image/image_io.h"
#include "reflect/output/headless.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/scene/animate.h"
#include "video_writer.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out += escaped;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

struct Progress {
    uint32_t frame;
    double time;
    std::string output;
    const char* what;  // written, encoded or skipped
    size_t done, total;
    double elapsed;
    double eta;  // negative: not known yet
};

void report(const Progress& p, bool json) {
    if (json) {
        std::fprintf(stderr,
                     "{\"frame\":%u,\"time\":%.6f,\"output\":%s,\"skipped\":%s,\"done\":%zu,\"total\":%zu,"
                     "\"elapsed_s\":%.3f,\"eta_s\":%s}\n",
                     p.frame, p.time, jsonString(p.output).c_str(), std::string(p.what) == "skipped" ? "true" : "false",
                     p.done, p.total, p.elapsed, p.eta < 0.0 ? "null" : std::to_string(p.eta).c_str());
    } else {
        std::fprintf(stderr, "frame %u (%.3f s) %s: %s, %zu/%zu, %.1f s", p.frame, p.time, p.what, p.output.c_str(),
                     p.done, p.total, p.elapsed);
        if (p.eta >= 0.0) std::fprintf(stderr, ", ETA %.1f s", p.eta);
        std::fputc('\n', stderr);
    }
}

}  // namespace

void requireSequenceOutputs(const RenderOptions& options, const std::filesystem::path& scenePath,
                            const ShotCamera& camera) {
    if (writesImages(options))
        for (const uint32_t frame : options.frames)
            cli::requireWritableImage(shotPath(outputPattern(options), scenePath, camera, frame));
    if (!options.video.empty()) cli::requireWritableFile(shotPath(options.video, scenePath, camera));
}

std::vector<uint32_t> framesToRender(const RenderOptions& options, const std::filesystem::path& scenePath,
                                     const ShotCamera& camera) {
    if (!options.skipExisting) return options.frames;
    std::vector<uint32_t> frames;
    size_t done = 0;
    for (const uint32_t frame : options.frames) {
        const std::filesystem::path output = shotPath(outputPattern(options), scenePath, camera, frame);
        ++done;
        if (!std::filesystem::exists(output))
            frames.push_back(frame);
        else
            report({frame, double(frame) / options.fps, output.string(), "skipped", done, options.frames.size(), 0.0,
                    -1.0},
                   options.jsonProgress);
    }
    return frames;
}

ProbeFaceCount renderSequence(const RenderOptions& options, const Shot& shot, const std::vector<uint32_t>& frames,
                              const ShotDevice& device, engine::LiveScene& scene) {
    const auto start = Clock::now();
    const uint64_t capturedBefore = scene.probeSchedule().capturedFaces();
    const size_t skipped = options.frames.size() - frames.size(), total = options.frames.size();
    const bool images = writesImages(options);
    const std::filesystem::path videoPath =
        options.video.empty() ? "" : shotPath(options.video, shot.scenePath, shot.camera);
    std::optional<VideoWriter> video;
    if (!videoPath.empty()) video.emplace(videoPath, options.scene.width, options.scene.height, options.fps);
    // The frame being written while the next one renders; its line is
    // printed once it is on disk.
    struct Written {
        uint32_t frame;
        std::filesystem::path output;
        std::future<void> done;
    };
    std::optional<Written> writing;
    size_t written = 0;
    const auto finishWriting = [&] {
        writing->done.get();  // its failure ends the run, with its own message
        ++written;
        const double elapsed = secondsSince(start);
        report({writing->frame, double(writing->frame) / options.fps, writing->output.string(),
                images ? "written" : "encoded", skipped + written, total, elapsed,
                elapsed / double(written) * double(frames.size() - written)},
               options.jsonProgress);
        writing.reset();
    };
    // A probe face whose content key (everything its capture depends on) is
    // what it was at its last capture holds the image a fresh capture would
    // draw, so reusing it keeps frame n the same alone or in any chunk, and a
    // probe that sees nothing move costs nothing after the first frame.
    engine::RenderSettings settings = options.scene.settings;
    settings.probeUpdate = engine::ProbeUpdate::OnChange;
    for (size_t i = 0; i < frames.size(); ++i) {
        const uint32_t frame = frames[i];
        engine::animateScene(scene.scene(), float(double(frame) / options.fps), shot.animation);
        const engine::View view = shotView(options, shot.camera, scene.scene(), shot.restBounds, frame);
        engine::Pixels pixels =
            engine::renderToPixels(device.context, device.renderer, scene, device.target, view, settings);
        if (writing) finishWriting();
        const std::filesystem::path output =
            images ? shotPath(outputPattern(options), shot.scenePath, shot.camera, frame) : videoPath;
        // A video frame lasts until the next one; the last as long as the one before it.
        const int64_t tick = int64_t(frame) - int64_t(frames.front());
        const int64_t duration = i + 1 < frames.size() ? int64_t(frames[i + 1]) - int64_t(frame)
                                 : i > 0               ? int64_t(frame) - int64_t(frames[i - 1])
                                                       : 1;
        VideoWriter* encoder = video ? &*video : nullptr;
        writing = Written{
            frame, output,
            std::async(std::launch::async, [images, output, encoder, tick, duration, image = std::move(pixels)] {
                if (images) engine::writeImage(output, image);
                if (encoder) encoder->write(image, tick, duration);
            })};
    }
    if (writing) finishWriting();
    if (video) video->finish();
    const uint64_t faces = scene.probeEnvironmentMap() == engine::EnvironmentMap::Paraboloid &&
                                   scene.probeParaboloidCapture() == engine::ParaboloidCapture::Warp
                               ? 2
                               : 6;
    return {scene.probeSchedule().capturedFaces() - capturedBefore,
            uint64_t(scene.probeCount()) * faces * frames.size()};
}
