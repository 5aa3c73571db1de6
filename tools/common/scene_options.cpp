#include "common/scene_options.h"

#include <cmath>
#include <map>
#include <sstream>

#include "common/cli_values.h"

namespace cli {
namespace {

template <typename Enum>
std::map<std::string, Enum> choiceMap(const std::vector<std::pair<std::string, Enum>>& names, bool withFirst) {
    std::map<std::string, Enum> map;
    for (size_t i = withFirst ? 0 : 1; i < names.size(); ++i) map.emplace(names[i].first, names[i].second);
    return map;
}

template <typename Enum>
std::string lookUpName(const std::vector<std::pair<std::string, Enum>>& names, Enum value) {
    for (const auto& [name, v] : names)
        if (v == value) return name;
    return "?";
}

// "--debug VIEW" and every view's name, with what it shows where the name
// alone does not say, wrapped into the usage's description column.
std::string debugViewUsage() {
    std::vector<std::string> words = {"show", "one", "shading", "input:"};
    for (size_t i = 1; i < engine::kDebugViewNames.size(); ++i) {
        const engine::DebugViewName& v = engine::kDebugViewNames[i];
        std::istringstream item(std::string(v.name) + (*v.shows ? std::string(" (") + v.shows + ")" : "") +
                                (i + 1 < engine::kDebugViewNames.size() ? "," : ""));
        for (std::string word; item >> word;) words.push_back(word);
    }
    constexpr size_t kDescriptionColumn = 25, kWidth = 80;
    std::string text = "  --debug VIEW";
    text.resize(kDescriptionColumn - 1, ' ');
    size_t column = text.size();
    for (const std::string& word : words) {
        if (column + 1 + word.size() > kWidth) {
            text += "\n" + std::string(kDescriptionColumn - 1, ' ');
            column = kDescriptionColumn - 1;
        }
        text += " " + word;
        column += 1 + word.size();
    }
    return text + "\n";
}

}  // namespace

const std::vector<std::pair<std::string, engine::DebugView>>& debugViewNames() {
    static const std::vector<std::pair<std::string, engine::DebugView>> names = [] {
        std::vector<std::pair<std::string, engine::DebugView>> list;
        for (const engine::DebugViewName& v : engine::kDebugViewNames) list.emplace_back(v.name, v.view);
        return list;
    }();
    return names;
}

const std::vector<std::pair<std::string, engine::Tonemap>>& tonemapNames() {
    static const std::vector<std::pair<std::string, engine::Tonemap>> names = {
        {"neutral", engine::Tonemap::Neutral}, {"aces", engine::Tonemap::Aces}, {"none", engine::Tonemap::None}};
    return names;
}

std::string nameOf(engine::DebugView view) { return lookUpName(debugViewNames(), view); }
std::string nameOf(engine::Tonemap tonemap) { return lookUpName(tonemapNames(), tonemap); }

std::string sceneOptionsUsage(const std::string& antiAliasingLines) {
    return std::string(R"(  --camera N             use the scene's camera N (default: its first camera;
                         scenes without one are framed automatically)
  --eye X,Y,Z            place the camera explicitly, looking at --target
  --target X,Y,Z         (default 0,0,0), with --up (default 0,1,0) and
  --up X,Y,Z             --fov (vertical, degrees, default 45)
  --fov DEGREES
  --env PANORAMA         an equirectangular panorama (PNG, JPEG, HDR, EXR) as the
                         environment: background, reflections, ambient light
                         (default: a sky gradient)
  --scene N              show the file's scene N (default: the file's "scene",
                         else scene 0)
  --time SECONDS         pose the scene's animations at this time (each one
                         loops); without it, the rest pose
  --animation WHICH      the animations that play: all (default), an index or
                         a name
  --variant NAME         the material variant (KHR_materials_variants) to show,
                         by name or index (default: none, the file's materials)
  --confine-files        read external files only from the scene file's folder
                         and below (for files from untrusted sources; glTF
                         allows URIs like ../textures/a.png)
)" + antiAliasingLines + R"(  --samples N            the same as --aa msaaN (--samples 1: --aa none)
  --anisotropy N         anisotropic texture filtering, 1 to 16 (default 1)
  --deformation WHERE    where skins and morph targets pose vertices: compute
                         (default: once a frame, in a compute pass) or vertex
                         (in every draw's vertex shader)
  --tonemap MODE         neutral (default), aces or none
  --mip-filter MODE      how the mip levels of the environment and of live
                         probes, which rough surfaces read, are made: ggx
                         (default: the GGX lobe of each level's roughness,
                         importance-sampled across faces) or box (2x2
                         averages, face by face)
  --env-map KIND         how the environment and live probes are stored and
                         read: cube (default), sphere (one map resampled
                         from the cube, centred on the camera's view axis,
                         remade every frame) or paraboloid (two maps, one per
                         hemisphere about world Z, resampled from the cube)
  --exposure EV          exposure in stops (default 0)
)") + debugViewUsage() + R"(  --no-normal-maps       ignore normal textures
  --no-environment       a black background and no environment light

Live reflections: objects whose material says extras.reflective, or is a
mirror (metallic >= 0.9, roughness <= 0.1), get a probe that captures the
scene around them (without themselves) into a cube map every frame.
  --no-reflections       no probes: every surface reflects the environment
  --probe NODE           give node NODE a probe (repeatable)
  --no-probe NODE        never give node NODE a probe (repeatable)
  --probe-size N         texels along a probe face, 16 to 2048 (default 256)
  --probe-at X,Y,Z       capture from this point instead of the centre of each
                         probe's object
  --probe-box MODE       what probes' reflections are projected onto: box
                         (default: the owner node's extras.probeBox, else a
                         box fitted to the walls around the probe, so that a
                         surface shows what its own reflected ray meets) or
                         none (read from the probe's centre, as if everything
                         reflected were far away)
  --paraboloid-capture HOW  how probes' paraboloid maps (--env-map paraboloid)
                         are drawn: resample (default: from the six faces of
                         a cube) or warp (two passes, one per hemisphere,
                         each vertex moved into the map; edges stay
                         straight where the map bends them, so large
                         triangles come out the wrong shape; box-filtered
                         levels)
  --validate             run with the Vulkan validation layer; exit 3 if it
                         reports any warning or error
  --device N             use Vulkan device N (default: the best one)
)";
}

bool SceneOptionParser::parse(const std::string& arg, const std::function<std::string()>& value) {
    SceneOptions& o = options_;
    if (arg == "--env") o.environment = value();
    else if (arg == "--time") {
        o.time = parseFloat(arg, value());
        if (*o.time < 0.0f || *o.time > 1e6f) throw UsageError("--time must be between 0 and 1000000 seconds");
    }
    else if (arg == "--scene") o.sceneIndex = int(parseInt(arg, value(), 0, 1 << 20));
    else if (arg == "--animation") {
        o.animation = value();
        if (o.animation.empty()) throw UsageError("--animation needs all, an index or a name");
    }
    else if (arg == "--variant") {
        o.variant = value();
        if (o.variant.empty()) throw UsageError("--variant needs a name or an index");
    }
    else if (arg == "--width") o.width = uint32_t(parseInt(arg, value(), 1, 16384));
    else if (arg == "--height") o.height = uint32_t(parseInt(arg, value(), 1, 16384));
    else if (arg == "--camera") o.camera = int(parseInt(arg, value(), 0, 1 << 20));
    else if (arg == "--eye") { camera_.eye = parseVec3(arg, value()); explicitEye_ = true; }
    else if (arg == "--target") { camera_.target = parseVec3(arg, value()); cameraDetail_ = true; }
    else if (arg == "--up") {
        camera_.up = parseVec3(arg, value());
        if (glm::length(camera_.up) < 1e-6f) throw UsageError("--up must not be the zero vector");
        cameraDetail_ = true;
    }
    else if (arg == "--fov") {
        camera_.fovDegrees = parseFloat(arg, value());
        if (camera_.fovDegrees <= 0.0f || camera_.fovDegrees >= 180.0f)
            throw UsageError("--fov must be between 0 and 180 degrees");
        cameraDetail_ = true;
    }
    else if (arg == "--aa") {
        o.antiAliasing = parseChoice(arg, value(), choiceMap(antiAliasingNames(), true));
        aaGiven_ = true;
    }
    else if (arg == "--samples") {
        const std::string text = value();
        if (text != "1" && text != "2" && text != "4" && text != "8")
            throw UsageError("--samples must be 1, 2, 4 or 8, not '" + text + "'");
        o.antiAliasing = text == "1" ? AntiAliasing::None
                       : text == "2" ? AntiAliasing::Msaa2
                       : text == "4" ? AntiAliasing::Msaa4
                                     : AntiAliasing::Msaa8;
        samplesGiven_ = true;
    }
    else if (arg == "--anisotropy") o.upload.maxAnisotropy = float(parseInt(arg, value(), 1, 16));
    else if (arg == "--deformation")
        o.upload.deformation = parseChoice(
            arg, value(),
            std::map<std::string, engine::DeformationStage>{{"compute", engine::DeformationStage::ComputePass},
                                                            {"vertex", engine::DeformationStage::VertexShader}});
    else if (arg == "--mip-filter") {
        // The static environment's levels and the live probes' alike.
        o.settings.environmentFilter = parseChoice(
            arg, value(),
            std::map<std::string, engine::MipFilter>{{"box", engine::MipFilter::Box}, {"ggx", engine::MipFilter::Ggx}});
        o.probes.mipFilter = o.settings.environmentFilter;
    } else if (arg == "--env-map") {
        o.settings.environmentMap =
            parseChoice(arg, value(),
                        std::map<std::string, engine::EnvironmentMap>{{"cube", engine::EnvironmentMap::Cube},
                                                                      {"sphere", engine::EnvironmentMap::Sphere},
                                                                      {"paraboloid", engine::EnvironmentMap::Paraboloid}});
        o.probes.environmentMap = o.settings.environmentMap;
    }
    else if (arg == "--tonemap") o.settings.tonemap = parseChoice(arg, value(), choiceMap(tonemapNames(), true));
    else if (arg == "--exposure") {
        o.settings.exposure = parseFloat(arg, value());
        if (std::abs(o.settings.exposure) > 32.0f) throw UsageError("--exposure must be between -32 and 32 stops");
    }
    // "none" is what the viewer cycles back to, not something to ask for.
    else if (arg == "--debug") o.settings.debugView = parseChoice(arg, value(), choiceMap(debugViewNames(), false));
    else if (arg == "--no-normal-maps") o.settings.normalMaps = false;
    else if (arg == "--no-reflections") o.settings.reflections = false;
    else if (arg == "--no-environment") o.settings.environment = false;
    else if (arg == "--probe-size")
        o.probes.size = uint32_t(parseInt(arg, value(), engine::kMinProbeSize, engine::kMaxProbeSize));
    else if (arg == "--probe") o.probes.add.push_back(value());
    else if (arg == "--no-probe") o.probes.remove.push_back(value());
    else if (arg == "--probe-at") o.probes.position = parseVec3(arg, value());
    else if (arg == "--probe-box")
        o.probes.parallax = parseChoice(arg, value(),
                                        std::map<std::string, engine::ProbeParallax>{
                                            {"box", engine::ProbeParallax::Box}, {"none", engine::ProbeParallax::None}});
    else if (arg == "--paraboloid-capture")
        o.probes.paraboloidCapture =
            parseChoice(arg, value(),
                        std::map<std::string, engine::ParaboloidCapture>{{"resample", engine::ParaboloidCapture::Resample},
                                                                         {"warp", engine::ParaboloidCapture::Warp}});
    else if (arg == "--validate") o.validate = true;
    else if (arg == "--confine-files") o.confineFiles = true;
    else if (arg == "--device") o.device = int(parseInt(arg, value(), 0, 64));
    else if (arg.empty()) throw UsageError("an empty argument is not a scene");
    else if (arg[0] == '-') return false;
    else if (o.scene.empty()) o.scene = arg;
    else throw UsageError("more than one scene given ('" + o.scene + "' and '" + arg + "')");
    return true;
}

void SceneOptionParser::finish() {
    if (aaGiven_ && samplesGiven_) throw UsageError("--aa and --samples exclude each other (--samples N is --aa msaaN)");
    if (cameraDetail_ && !explicitEye_) throw UsageError("--target, --up and --fov need --eye");
    if (explicitEye_ && options_.camera) throw UsageError("--camera and --eye exclude each other");
    if (explicitEye_) options_.explicitCamera = camera_;
    if (options_.probes.paraboloidCapture == engine::ParaboloidCapture::Warp &&
        options_.probes.environmentMap != engine::EnvironmentMap::Paraboloid)
        throw UsageError("--paraboloid-capture warp needs --env-map paraboloid");
}

}  // namespace cli
