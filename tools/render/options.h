#pragma once
// The render tool's command line.

#include <optional>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "engine/probe_sites.h"
#include "engine/render_settings.h"

struct ExplicitCamera {
    glm::vec3 eye{0.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovDegrees = 45.0f;
};

struct RenderOptions {
    std::string scene;   // empty: the project's default scene
    std::string output;  // empty: <scene name>.png
    std::string environment;  // an equirectangular panorama; empty: the sky gradient
    uint32_t width = 1280;
    uint32_t height = 720;
    std::optional<int> camera;                   // index among the scene's cameras
    std::optional<ExplicitCamera> explicitCamera;
    std::optional<float> time;  // seconds into the scene's animations; none: the rest pose
    uint32_t samples = 4;
    float anisotropy = 1.0f;
    engine::RenderSettings settings;
    engine::ProbeOptions probes;
    std::string dumpProbe;        // where to write the first probe's faces as a cross; empty: nowhere
    std::string dumpEnvironment;  // likewise for the static environment
    bool validate = false;
    int device = -1;
    bool help = false;
    bool version = false;
};

// Throws UsageError for anything it cannot make sense of.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
RenderOptions parseOptions(int argc, char** argv);
const char* usageText();
