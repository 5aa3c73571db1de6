#pragma once
// The options render and viewer share, with the same meaning in both: which
// scene, seen from where, drawn how, on which device. Each tool parses its
// own options first and hands every other argument to SceneOptionParser.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "common/anti_aliasing.h"
#include "reflect/scene/probe_sites.h"
#include "reflect/scene/render_settings.h"
#include "reflect/upload/gpu_scene.h"

namespace cli {

struct ExplicitCamera {
    glm::vec3 eye{0.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovDegrees = 45.0f;
};

struct SceneOptions {
    std::string scene;        // empty: the project's default scene
    std::string environment;  // an equirectangular panorama; empty: the sky gradient
    uint32_t width = 1280;
    uint32_t height = 720;
    std::optional<int> camera;  // index among the scene's cameras
    std::optional<ExplicitCamera> explicitCamera;
    std::optional<int> sceneIndex;  // which of the file's scenes; none: its `scene`, else 0
    std::optional<float> time;  // seconds into the scene's animations; none: the rest pose
    std::string animation = "all";  // which animations play: "all", an index or a name
    std::string variant;            // KHR_materials_variants: a name or an index; empty: none
    bool confineFiles = false;      // external files only from the scene file's folder
    // Each tool sets its own default before parsing (render's is here).
    AntiAliasing antiAliasing = AntiAliasing::Msaa4;
    engine::GpuSceneOptions upload;  // texture filtering, where skins and morphs are posed
    engine::RenderSettings settings;
    engine::ProbeOptions probes;
    bool validate = false;
    int device = -1;
};

class SceneOptionParser {
public:
    explicit SceneOptionParser(SceneOptions& options) : options_(options) {}
    // Takes `arg` (reading its value through `value` where it has one) when
    // it is a shared option or the scene; false for any other option.
    bool parse(const std::string& arg, const std::function<std::string()>& value);
    // After the last argument: checks how the camera options combine.
    void finish();

private:
    SceneOptions& options_;
    ExplicitCamera camera_;
    bool explicitEye_ = false, cameraDetail_ = false;
    bool aaGiven_ = false, samplesGiven_ = false;
};

// The --help lines for the shared options (without --width/--height, whose
// wording differs between an image and a window), with the tool's own
// description of --aa (which modes it offers, its default and why).
std::string sceneOptionsUsage(const std::string& antiAliasingLines);

// Names as the command line and the viewer's overlay spell them.
const std::vector<std::pair<std::string, engine::DebugView>>& debugViewNames();  // "none" first
const std::vector<std::pair<std::string, engine::Tonemap>>& tonemapNames();
std::string nameOf(engine::DebugView view);
std::string nameOf(engine::Tonemap tonemap);

}  // namespace cli
