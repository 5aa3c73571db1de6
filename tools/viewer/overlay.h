#pragma once
// The Dear ImGui overlay: a panel with frame times and their graph, probe
// and main-pass GPU times, the light's direction and the toggles, and a
// help window listing the keys. Drawn in the presenter's render pass over
// the blitted image (ImGui 1.86's Vulkan backend needs a VkRenderPass).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "reflect/passes/renderer.h"
#include "reflect/scene/render_settings.h"
#include "reflect/vulkan/resources.h"
#include "window.h"

namespace engine {
class Context;
}

namespace viewer {

// The live probes, and the GPU times of the last finished frame.
struct ProbeStatus {
    uint32_t count = 0;  // probes in the scene
    uint32_t size = 0;   // texels along a face
    std::optional<engine::FrameTimings> timings;  // none: no timestamps on this device
};

struct OverlayModel {
    // Shown.
    std::string scene;
    size_t triangles = 0;
    std::string camera;
    std::string device;
    VkExtent2D size{0, 0};
    double frameMs = 0.0, medianMs = 0.0;
    const std::vector<float>* graph = nullptr;  // recent frame times, ms
    ProbeStatus probes;
    uint32_t coarseProbes = 0;        // probes showing coarse captures
    uint32_t coarsestProbeLevel = 0;  // the coarsest of them: size >> level
    float resolutionScale = 1.0f;  // of the main pass, this frame
    double budgetMs = 0.0;         // of a frame, from --target-fps; 0: none
    std::string light;        // which light the direction belongs to
    std::optional<glm::vec3> lightDirection;  // where it shines, world space
    double sceneTime = 0.0;
    bool animated = false;
    bool restPose = false;    // never posed by its animations yet
    std::vector<std::string> animations;  // the choices: all together, then each
    std::string message;      // the last error, e.g. of a dropped file
    // Changed through the panel.
    engine::RenderSettings* settings = nullptr;
    bool* paused = nullptr;
    bool* fxaa = nullptr;
    int* animationChoice = nullptr;  // into `animations`
    uint32_t samples = 1;  // the renderer's multisampling (fixed for the session)
};

class Overlay {
public:
    Overlay(const engine::Context& context, const Window& window, VkRenderPass renderPass, uint32_t framesInFlight);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    // Every frame, shown or not, so that ImGui's input state keeps up.
    void build(const OverlayModel& model, bool panel, bool help);
    // Inside the render pass, when build() was asked to show something.
    void record(VkCommandBuffer cmd);
    bool wantsMouse() const;
    bool wantsKeyboard() const;

private:
    void drawPanel(const OverlayModel& model);
    void drawHelp();

    const engine::Context& context_;
    engine::DescriptorPool pool_;  // destroyed after the destructor has shut the backend down
    bool shown_ = false;
};

}  // namespace viewer
