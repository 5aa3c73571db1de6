#include "sequence.h"

#include <chrono>
#include <cstdio>
#include <future>
#include <optional>
#include <string>

#include "common/scene_view.h"
#include "reflect/image/image_io.h"
#include "reflect/output/headless.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/scene/animate.h"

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
    bool skipped;
    size_t done, total;
    double elapsed;
    double eta;  // negative: not known yet
};

void report(const Progress& p, bool json) {
    if (json) {
        std::fprintf(stderr,
                     "{\"frame\":%u,\"time\":%.6f,\"output\":%s,\"skipped\":%s,\"done\":%zu,\"total\":%zu,"
                     "\"elapsed_s\":%.3f,\"eta_s\":%s}\n",
                     p.frame, p.time, jsonString(p.output).c_str(), p.skipped ? "true" : "false", p.done, p.total,
                     p.elapsed, p.eta < 0.0 ? "null" : std::to_string(p.eta).c_str());
    } else {
        std::fprintf(stderr, "frame %u (%.3f s) %s %s, %zu/%zu, %.1f s", p.frame, p.time,
                     p.skipped ? "skipped:" : "written:", p.output.c_str(), p.done, p.total, p.elapsed);
        if (p.eta >= 0.0) std::fprintf(stderr, ", ETA %.1f s", p.eta);
        std::fputc('\n', stderr);
    }
}

}  // namespace

std::vector<uint32_t> framesToRender(const RenderOptions& options, const std::filesystem::path& scenePath) {
    if (!options.skipExisting) return options.frames;
    std::vector<uint32_t> frames;
    size_t done = 0;
    for (const uint32_t frame : options.frames) {
        const std::filesystem::path output = outputPath(options, scenePath, frame);
        ++done;
        if (!std::filesystem::exists(output))
            frames.push_back(frame);
        else
            report({frame, double(frame) / options.fps, output.string(), true, done, options.frames.size(), 0.0, -1.0},
                   options.jsonProgress);
    }
    return frames;
}

void renderSequence(const RenderOptions& options, const std::filesystem::path& scenePath,
                    const std::vector<uint32_t>& frames, int animation, const SequenceDevice& device,
                    engine::LiveScene& scene) {
    const auto start = Clock::now();
    const float aspect = float(options.scene.width) / float(options.scene.height);
    const size_t skipped = options.frames.size() - frames.size(), total = options.frames.size();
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
        report({writing->frame, double(writing->frame) / options.fps, writing->output.string(), false,
                skipped + written, total, elapsed, elapsed / double(written) * double(frames.size() - written)},
               options.jsonProgress);
        writing.reset();
    };
    for (const uint32_t frame : frames) {
        engine::animateScene(scene.scene(), float(double(frame) / options.fps), animation);
        const engine::View view = cli::chooseView(options.scene, scene.scene(), aspect);
        engine::Pixels pixels =
            engine::renderToPixels(device.context, device.renderer, scene, device.target, view, options.scene.settings);
        if (writing) finishWriting();
        const std::filesystem::path output = outputPath(options, scenePath, frame);
        writing = Written{frame, output, std::async(std::launch::async, [output, image = std::move(pixels)] {
                              engine::writeImage(output, image);
                          })};
    }
    if (writing) finishWriting();
}
