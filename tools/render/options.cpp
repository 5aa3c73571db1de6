#include "options.h"

#include <filesystem>

#include "common/frame_list.h"
#include "common/output_pattern.h"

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
    cli::checkOutputPattern(o.output);
    if (o.frames.empty()) {
        if (!sequenceOption.empty()) throw cli::UsageError(sequenceOption + " is an option of --frames");
        if (cli::namesTheFrame(o.output)) throw cli::UsageError("--output's {frame} needs --frames");
    } else {
        if (!o.output.empty() && !cli::namesTheFrame(o.output))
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

std::filesystem::path outputPath(const RenderOptions& options, const std::filesystem::path& scenePath, uint32_t frame) {
    cli::OutputNames names;
    names.frame = frame;
    names.scene = scenePath.stem().string();
    names.camera = options.scene.camera           ? "camera" + std::to_string(*options.scene.camera)
                   : options.scene.explicitCamera ? "view"
                                                  : "default";
    const std::string pattern = !options.output.empty()  ? options.output
                                : options.frames.empty() ? "{scene}.png"
                                                         : "{scene}_{frame:04}.png";
    return cli::expandOutputPattern(pattern, names);
}

const std::string& usageText() {
    static const std::string text = std::string(R"(usage: reflect-render [SCENE.gltf|SCENE.glb] [-o OUT.png] [options]

Renders a glTF 2.0 scene to an image, without a window. With no scene, renders
the project's default scene.

  -o, --output FILE      image to write (default: {scene}.png, with --frames
                         {scene}_{frame:04}.png); the format follows the
                         extension (.png, .jpg, .tif). FILE may hold {scene}
                         (the scene file's name), {camera} (camera0, ... for
                         --camera N, view for --eye, else default), {frame}
                         and {frame:04} (zero-padded), the last two with
                         --frames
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
                         closer, at 4-6x the cost; fxaa, the viewer's, adds
                         10-40% but softens texture detail)
)") +
                                    R"(
Sequences, in one process (scene, device and pipelines set up once; each
frame posed, its probes captured afresh, so that a frame is the same
whichever chunk renders it):
  --frames LIST          render frames LIST: 1-240, 1-240:2 (every second),
                         1-30,35,40-50; frame n is at n / FPS seconds
  --fps FPS              frames a second of scene time (default 30)
  --skip-existing        leave out frames whose file exists
  --progress text|json   a line on stderr per frame (frame, time, file, count,
                         ETA), as text (default) or one JSON object a line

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
