#include "sequence.h"

#include <chrono>
#include <cstdio>
#include <future>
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
        std::fprintf(stderr, "frame %u (%.3f s) %s %s, %zu/%zu, %.1f s", p.frame, p.time, p.skipped ? "skipped:" : "->",
                     p.output.c_str(), p.done, p.total, p.elapsed);
        if (p.eta >= 0.0) std::fprintf(stderr, ", ETA %.1f s", p.eta);
        std::fputc('\n', stderr);
    }
}

}  // namespace

size_t renderSequence(const RenderOptions& options, const std::filesystem::path& scenePath, int animation,
                      const SequenceDevice& device, engine::LiveScene& scene) {
    const auto start = Clock::now();
    const float aspect = float(options.scene.width) / float(options.scene.height);
    const size_t total = options.frames.size();
    size_t done = 0, rendered = 0;
    double renderingSeconds = 0.0;  // of the frames rendered, to estimate the rest
    std::future<void> writing;      // the previous frame's image, written while this one renders
    for (const uint32_t frame : options.frames) {
        const std::filesystem::path output = outputPath(options, scenePath, frame);
        const double time = double(frame) / options.fps;
        ++done;
        if (options.skipExisting && std::filesystem::exists(output)) {
            report({frame, time, output.string(), true, done, total, secondsSince(start), -1.0}, options.jsonProgress);
            continue;
        }
        const auto frameStart = Clock::now();
        engine::animateScene(scene.scene(), float(time), animation);
        const engine::View view = cli::chooseView(options.scene, scene.scene(), aspect);
        engine::Pixels pixels =
            engine::renderToPixels(device.context, device.renderer, scene, device.target, view, options.scene.settings);
        if (writing.valid()) writing.get();  // its failure ends the run, with its own message
        writing =
            std::async(std::launch::async, [output, image = std::move(pixels)] { engine::writeImage(output, image); });
        renderingSeconds += secondsSince(frameStart);
        ++rendered;
        const size_t left = total - done;
        report({frame, time, output.string(), false, done, total, secondsSince(start),
                renderingSeconds / double(rendered) * double(left)},
               options.jsonProgress);
    }
    if (writing.valid()) writing.get();
    return rendered;
}
