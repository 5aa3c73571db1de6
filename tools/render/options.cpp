#include "options.h"

#include <algorithm>
#include <filesystem>

#include "common/frame_list.h"
#include "common/output_pattern.h"
#include "video_writer.h"

RenderOptions parseOptions(int argc, char** argv) {
    RenderOptions o;
    cli::SceneOptionParser shared(o.scene);
    std::string traceOption;  // one of the ray tracer's options, when given
    std::string sequenceOption;  // one of --frames's options, when given
    cli::forEachArgument(argc, argv, [&](const std::string& arg, const std::function<std::string()>& value) {
        if (arg == "-h" || arg == "--help") o.help = true;
        else if (arg == "--version") o.version = true;
        else if (arg == "-o" || arg == "--output") o.output = value();
        else if (arg == "--frames") o.frames = cli::parseFrameList(value());
        else if (arg == "--turntable") o.turntable = uint32_t(cli::parseInt(arg, value(), 1, cli::kMaxFrames));
        else if (arg == "--camera") {
            const std::string which = value();
            if (which == "all") o.allCameras = true;
            else return shared.parse(arg, [&] { return which; });
        }
        else if (arg == "--video") o.video = value();
        else if (arg == "--fps") {
            o.fps = cli::parseFloat(arg, value());
            if (!(o.fps > 0.0 && o.fps <= 1000.0)) throw cli::UsageError("--fps expects more than 0 and up to 1000");
            sequenceOption = arg;
        }
        else if (arg == "--skip-existing") {
            o.skipExisting = true;
            sequenceOption = arg;
        }
        else if (arg == "--progress") {
            o.jsonProgress = cli::parseChoice<bool>(arg, value(), {{"text", false}, {"json", true}});
            sequenceOption = arg;
        }
        else if (arg == "--dump-probe") o.dumpProbe = value();
        else if (arg == "--dump-environment") o.dumpEnvironment = value();
        else if (arg == "--list-variants") o.listVariants = true;
        else if (arg == "--raytrace") o.raytrace = true;
        else if (arg == "--reference") o.reference = value();
        else if (arg == "--reference-threshold") {
            o.referenceThreshold = cli::parseFloat(arg, value());
            if (!(o.referenceThreshold >= 0.0)) throw cli::UsageError("--reference-threshold must not be negative");
        }
        else if (arg == "--spp") {
            o.samplesPerPixel = uint32_t(cli::parseInt(arg, value(), 1, 1 << 16));
            traceOption = arg;
        }
        else if (arg == "--bounces") {
            o.bounces = uint32_t(cli::parseInt(arg, value(), 0, 64));
            traceOption = arg;
        }
        else if (arg == "--seed") {
            o.seed = uint32_t(cli::parseInt(arg, value(), 0, INT32_MAX));
            traceOption = arg;
        }
        else if (!arg.empty() && arg[0] != '-' && !o.scene.scene.empty()) o.moreScenes.push_back(arg);
        else return shared.parse(arg, value);
        return true;
    });
    shared.finish();
    if (o.raytrace && o.scene.settings.debugView != engine::DebugView::None)
        throw cli::UsageError("--raytrace has no debug views (--debug is the raster path's)");
    if (o.raytrace && (!o.dumpProbe.empty() || !o.dumpEnvironment.empty()))
        throw cli::UsageError("--raytrace has no probes to dump");
    if (!o.dumpProbe.empty() && o.scene.probes.paraboloidCapture == engine::ParaboloidCapture::Warp)
        throw cli::UsageError("--dump-probe shows a probe's cube, which --paraboloid-capture warp does not draw");
    if (!o.raytrace && !traceOption.empty()) throw cli::UsageError(traceOption + " is an option of --raytrace");
    if (o.turntable > 0) {
        if (o.scene.camera || o.allCameras)
            throw cli::UsageError("--turntable orbits the framing camera (or --eye), not a scene camera");
        if (o.frames.empty())
            for (uint32_t n = 0; n < o.turntable; ++n) o.frames.push_back(n);
    }
    if (o.allCameras && o.scene.explicitCamera) throw cli::UsageError("--camera all and --eye exclude each other");
    if (o.allCameras && o.scene.camera) throw cli::UsageError("--camera all and --camera N exclude each other");
    const bool batch = !o.moreScenes.empty() || o.allCameras;
    if (o.raytrace && batch) throw cli::UsageError("--raytrace renders one scene through one camera");
    if (batch && (!o.dumpProbe.empty() || !o.dumpEnvironment.empty() || !o.reference.empty() || o.listVariants))
        throw cli::UsageError(
            "several scenes or --camera all: probe dumps, --reference and --list-variants are for one image");
    cli::checkOutputPattern("--output", o.output);
    cli::checkOutputPattern("--video", o.video);
    // Every placeholder a run needs, so that no two of its images share a file.
    const auto requirePlaceholder = [](const std::string& option, const std::string& pattern,
                                       const std::string& name, const std::string& why) {
        if (!pattern.empty() && !cli::namesPlaceholder(pattern, name))
            throw cli::UsageError(option + " must hold {" + name + "} " + why);
    };
    const std::string sameFile = ", or they would all be written to one file";
    if (!o.moreScenes.empty()) {
        requirePlaceholder("--output", o.output, "scene", "with several scenes" + sameFile);
        requirePlaceholder("--video", o.video, "scene", "with several scenes" + sameFile);
    }
    if (o.allCameras) {
        requirePlaceholder("--output", o.output, "camera", "with --camera all" + sameFile);
        requirePlaceholder("--video", o.video, "camera", "with --camera all" + sameFile);
    }
    if (!o.video.empty()) {
        if (o.frames.empty()) throw cli::UsageError("--video needs a sequence (--frames or --turntable)");
        if (cli::namesPlaceholder(o.video, "frame")) throw cli::UsageError("--video holds every frame: no {frame}");
        if (o.skipExisting) throw cli::UsageError("--video holds every frame, which --skip-existing would leave out");
        if (!std::is_sorted(o.frames.begin(), o.frames.end()))
            throw cli::UsageError("--video needs its frames in increasing order");
        videoFormatOf(o.video);  // a usage error for an extension it cannot write
        if (o.scene.width % 2 != 0 || o.scene.height % 2 != 0)
            throw cli::UsageError("--video needs an even --width and --height (its colour is sampled in 2x2 blocks)");
    }
    if (o.frames.empty()) {
        // A still draws each material and probe owner once: compiling fewer
        // pipelines outweighs their slower draws.
        o.scene.upload.sharedPipelines = true;
        o.scene.settings.probeOwnerPipelines = false;
        if (!sequenceOption.empty()) throw cli::UsageError(sequenceOption + " is an option of --frames");
        if (cli::namesPlaceholder(o.output, "frame")) throw cli::UsageError("--output's {frame} needs --frames");
    } else {
        if (!o.output.empty() && !cli::namesPlaceholder(o.output, "frame"))
            throw cli::UsageError(
                "--output must hold {frame} or {frame:04} with --frames, or every frame would "
                "overwrite the last");
        const auto refuse = [](const std::string& what) {
            throw cli::UsageError("--frames renders a sequence, which has no " + what);
        };
        if (o.scene.time) refuse("single --time (frame n is at n / --fps)");
        if (o.raytrace) refuse("ray-traced form (--raytrace renders one image)");
        if (!o.dumpProbe.empty() || !o.dumpEnvironment.empty()) refuse("probe dumps");
        if (!o.reference.empty()) refuse("--reference");
        if (o.listVariants) refuse("--list-variants");
    }
    return o;
}

bool writesImages(const RenderOptions& options) { return options.video.empty() || !options.output.empty(); }

std::string outputPattern(const RenderOptions& options) {
    if (!options.output.empty()) return options.output;
    return std::string("{scene}") + (options.allCameras ? "_{camera}" : "") +
           (options.frames.empty() ? "" : "_{frame:04}") + ".png";
}

const std::string& usageText() {
    static const std::string text = std::string(R"(usage: reflect-render [SCENE.gltf|SCENE.glb ...] [-o OUT.png] [options]

Renders glTF 2.0 scenes to images, without a window. With no scene, renders
the project's default scene; with several, each in turn, on one device.

  -o, --output FILE      image to write (default: {scene}.png; with --camera
                         all {scene}_{camera}.png; in a sequence, with
                         _{frame:04} before the extension); the format follows
                         the extension (.png, .jpg, .tif). FILE may hold
                         {scene} (the scene file's name; needed with several
                         scenes), {camera} (camera0, ... for --camera N, view
                         for --eye, else default; needed with --camera all),
                         {frame} and {frame:04} (zero-padded; needed in a
                         sequence)
  --width N, --height N  output size in pixels (default 1280x720)
)") + cli::sceneOptionsUsage(R"(  --aa MODE              anti-aliasing: none; fxaa (a post pass over the
                         single-sampled frame); msaa2, msaa4, msaa8
                         (multisampling); ssaa2, ssaa4 (supersampling: 2x2 or
                         4x4 shaded samples per pixel, rendered at 2 or 4 times
                         the width and height and box-filtered in linear
                         light). msaaN uses the most samples the device
                         offers up to N (lavapipe: 1 or 4). Default msaa4: of
                         the modes under 3x the single-sampled pass's cost, it
                         comes closest to a 4x4-supersampled image (ssaa2 is
                         closer, at 4.6-6.4x the cost; fxaa, the viewer's, adds
                         14-25% to a still but softens texture detail)
)") +
                                    R"(
Sequences and batches, in one process (device and pipelines set up once,
each scene once; each frame posed, its probes captured afresh, so that a
frame is the same whichever chunk renders it):
  --frames LIST          render frames LIST: 1-240, 1-240:2 (every second),
                         1-30,35,40-50; frame n is at n / FPS seconds
  --fps FPS              frames a second of scene time (default 30)
  --skip-existing        leave out frames whose file exists
  --progress text|json   a line on stderr per frame (frame, time, file, count,
                         ETA), as text (default) or one JSON object a line
  --turntable N          a sequence of N frames (0 to N-1, or those --frames
                         names) orbiting the framing camera, or --eye around
                         --target, about the up axis: frame n turned 360 n / N
                         degrees, counter-clockwise seen from above; framed to
                         keep the scene at rest in view at every angle
  --camera all           each of the scene's cameras in turn (its own framing
                         when it has none), each image as --camera N gives it
  --video FILE           the sequence also as one video (.mp4 or .mkv: H.264,
                         .webm: VP9; 4:2:0, BT.709), each frame shown from its
                         time n / FPS, the first at 0; written whole or not at
                         all; without --output, no images. FILE may hold
                         {scene} and {camera}. Needs even sizes and frames in
                         increasing order

Exit status: 0 every image written; 1 bad input or options the scene cannot
meet (retrying will not help); 2 a usage error; 3 --validate saw validation
messages; 4 a failure of the machine (a lost device, memory exhausted, a full
disk), which a retry may not meet; 130 and 143 interrupted (SIGINT, SIGTERM).

The ray-traced reference (on the CPU, no device needed):
  --raytrace             trace what surfaces reflect and transmit (Embree)
                         instead of reading probes and the environment's mip
                         levels; all else is shaded as the raster path shades
                         it (the same BRDF, unshadowed lights, the
                         environment's diffuse light and display transform)
  --spp N                samples per pixel, stratified (default 16); they are
                         its anti-aliasing and its texture filtering
  --bounces N            reflections followed, and total internal reflections
                         inside a volume (default 4); transmitted and blended
                         layers are followed up to 32 in a row
  --seed N               the random sequences' seed (default 1): the same
                         input and seed give the same image

Against a reference image (the ray-traced one, say):
  --reference REF        compare the output with REF (the same size): print its
                         MAE, RMSE, PSNR and the share of pixels off by more
                         than 8 of 255; above the threshold, write the heat map
                         beside the output (OUT.diff.png) and exit 1
  --reference-threshold T  the largest RMSE, in 8-bit units, that passes
                         (default 2); reflect-compare compares any two images

Looking at what the probes saw:
  --dump-probe FILE      write the first probe's six faces as a labelled cross
                         (the environment's when no probe is live)
  --dump-environment FILE  the static environment's cube map, likewise
  --list-variants        print the scene's material variants, one "INDEX: NAME"
                         line each, and exit
  -h, --help             this text
  --version              the version
)";
    return text;
}
