#include "options.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace {

float parseFloat(const std::string& option, const std::string& text) {
    float value = 0.0f;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        throw UsageError(option + " expects a number, not '" + text + "'");
    return value;
}

long parseInt(const std::string& option, const std::string& text, long min, long max) {
    long value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
        throw UsageError(option + " expects a whole number, not '" + text + "'");
    if (value < min || value > max)
        throw UsageError(option + " must be between " + std::to_string(min) + " and " + std::to_string(max));
    return value;
}

glm::vec3 parseVec3(const std::string& option, const std::string& text) {
    glm::vec3 v;
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        size_t comma = text.find(',', start);
        if ((i < 2) != (comma != std::string::npos)) throw UsageError(option + " expects x,y,z, not '" + text + "'");
        v[i] = parseFloat(option, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma + 1;
    }
    return v;
}

template <typename Enum>
Enum parseChoice(const std::string& option, const std::string& text, const std::map<std::string, Enum>& choices) {
    auto it = choices.find(text);
    if (it != choices.end()) return it->second;
    std::string names;
    for (const auto& [name, value] : choices) names += (names.empty() ? "" : ", ") + name;
    throw UsageError(option + " expects one of " + names + ", not '" + text + "'");
}

}  // namespace

const char* usageText() {
    return R"(usage: render [SCENE.gltf|SCENE.glb] [-o OUT.png] [options]

Renders a glTF 2.0 scene to an image, without a window. With no scene, renders
the project's default scene.

  -o, --output FILE      image to write (default: the scene's name + .png);
                         the format follows the extension (.png, .jpg, .tif)
  --width N, --height N  output size in pixels (default 1280x720)
  --camera N             use the scene's camera N (default: its first camera;
                         scenes without one are framed automatically)
  --eye X,Y,Z            place the camera explicitly, looking at --target
  --target X,Y,Z         (default 0,0,0), with --up (default 0,1,0) and
  --up X,Y,Z             --fov (vertical, degrees, default 45)
  --fov DEGREES
  --env PANORAMA         an equirectangular panorama (PNG, JPEG, HDR, EXR) as the
                         environment: background, reflections, ambient light
                         (default: a sky gradient)
  --time SECONDS         pose the scene's animations at this time (each one
                         loops); without it, the rest pose
  --samples N            multisampling: 1, 2, 4 or 8 (default 4)
  --anisotropy N         anisotropic texture filtering, 1 to 16 (default 1)
  --tonemap MODE         neutral (default), aces or none
  --exposure EV          exposure in stops (default 0)
  --debug VIEW           show one shading input: basecolor, normal (shading
                         normal), geometric-normal, tangent, bitangent, uv,
                         normal-texel, tangent-light (the first light in the
                         tangent frame), diffuse (Lambert term of the lights),
                         metallic-roughness, occlusion, emissive, reflection
                         (what each surface reflects, alone)
  --no-normal-maps       ignore normal textures

Live reflections: objects whose material says extras.reflective, or is a
mirror (metallic >= 0.9, roughness <= 0.1), get a probe that captures the
scene around them (without themselves) into a cube map every frame.
  --no-reflections       no probes: every surface reflects the environment
  --probe NODE           give node NODE a probe (repeatable)
  --no-probe NODE        never give node NODE a probe (repeatable)
  --probe-size N         texels along a probe face, 16 to 2048 (default 256)
  --probe-at X,Y,Z       capture from this point instead of the centre of each
                         probe's object
  --dump-probe FILE      write the first probe's six faces as a labelled cross
                         (the environment's when the scene has no probe)
  --dump-environment FILE  the static environment's cube map, likewise
  --validate             run with the Vulkan validation layer; exit 3 if it
                         reports any warning or error
  --device N             use Vulkan device N (default: the best one)
  -h, --help             this text
  --version              the version
)";
}

RenderOptions parseOptions(int argc, char** argv) {
    RenderOptions o;
    ExplicitCamera camera;
    bool explicitEye = false, cameraDetail = false;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc || argv[i + 1][0] == '\0') throw UsageError(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") o.help = true;
        else if (arg == "--version") o.version = true;
        else if (arg == "-o" || arg == "--output") o.output = value();
        else if (arg == "--env") o.environment = value();
        else if (arg == "--time") {
            o.time = parseFloat(arg, value());
            if (*o.time < 0.0f || *o.time > 1e6f) throw UsageError("--time must be between 0 and 1000000 seconds");
        }
        else if (arg == "--width") o.width = uint32_t(parseInt(arg, value(), 1, 16384));
        else if (arg == "--height") o.height = uint32_t(parseInt(arg, value(), 1, 16384));
        else if (arg == "--camera") o.camera = int(parseInt(arg, value(), 0, 1 << 20));
        else if (arg == "--eye") { camera.eye = parseVec3(arg, value()); explicitEye = true; }
        else if (arg == "--target") { camera.target = parseVec3(arg, value()); cameraDetail = true; }
        else if (arg == "--up") {
            camera.up = parseVec3(arg, value());
            if (glm::length(camera.up) < 1e-6f) throw UsageError("--up must not be the zero vector");
            cameraDetail = true;
        }
        else if (arg == "--fov") {
            camera.fovDegrees = parseFloat(arg, value());
            if (camera.fovDegrees <= 0.0f || camera.fovDegrees >= 180.0f) throw UsageError("--fov must be between 0 and 180 degrees");
            cameraDetail = true;
        }
        else if (arg == "--samples") {
            long s = parseInt(arg, value(), 1, 8);
            if (s & (s - 1)) throw UsageError("--samples must be 1, 2, 4 or 8");
            o.samples = uint32_t(s);
        }
        else if (arg == "--anisotropy") o.anisotropy = float(parseInt(arg, value(), 1, 16));
        else if (arg == "--tonemap")
            o.settings.tonemap = parseChoice<engine::Tonemap>(
                arg, value(), {{"none", engine::Tonemap::None}, {"neutral", engine::Tonemap::Neutral}, {"aces", engine::Tonemap::Aces}});
        else if (arg == "--exposure") {
            o.settings.exposure = parseFloat(arg, value());
            if (std::abs(o.settings.exposure) > 32.0f) throw UsageError("--exposure must be between -32 and 32 stops");
        }
        else if (arg == "--debug")
            o.settings.debugView = parseChoice<engine::DebugView>(
                arg, value(),
                {{"basecolor", engine::DebugView::BaseColor}, {"normal", engine::DebugView::Normal},
                 {"geometric-normal", engine::DebugView::GeometricNormal}, {"tangent", engine::DebugView::Tangent},
                 {"bitangent", engine::DebugView::Bitangent}, {"uv", engine::DebugView::Uv},
                 {"normal-texel", engine::DebugView::NormalTexel},
                 {"tangent-light", engine::DebugView::TangentSpaceLight}, {"diffuse", engine::DebugView::Diffuse},
                 {"metallic-roughness", engine::DebugView::MetallicRoughness},
                 {"occlusion", engine::DebugView::Occlusion}, {"emissive", engine::DebugView::Emissive},
                 {"reflection", engine::DebugView::Reflection}});
        else if (arg == "--no-normal-maps") o.settings.normalMaps = false;
        else if (arg == "--no-reflections") o.settings.reflections = false;
        else if (arg == "--probe-size")
            o.probes.size = uint32_t(parseInt(arg, value(), engine::kMinProbeSize, engine::kMaxProbeSize));
        else if (arg == "--probe") o.probes.add.push_back(value());
        else if (arg == "--no-probe") o.probes.remove.push_back(value());
        else if (arg == "--probe-at") o.probes.position = parseVec3(arg, value());
        else if (arg == "--dump-probe") o.dumpProbe = value();
        else if (arg == "--dump-environment") o.dumpEnvironment = value();
        else if (arg == "--validate") o.validate = true;
        else if (arg == "--device") o.device = int(parseInt(arg, value(), 0, 64));
        else if (arg.empty()) throw UsageError("an empty argument is not a scene");
        else if (arg[0] == '-') throw UsageError("unknown option " + arg + " (see --help)");
        else if (o.scene.empty()) o.scene = arg;
        else throw UsageError("more than one scene given ('" + o.scene + "' and '" + arg + "')");
    }
    if (cameraDetail && !explicitEye) throw UsageError("--target, --up and --fov need --eye");
    if (explicitEye && o.camera) throw UsageError("--camera and --eye exclude each other");
    if (explicitEye) o.explicitCamera = camera;
    return o;
}
