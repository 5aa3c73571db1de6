#include "overlay.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "common/scene_options.h"
#include "controls.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"

namespace viewer {
namespace {

void checkImGuiResult(VkResult result) {
    if (result < 0) engine::throwVulkanError(result, "ImGui's Vulkan backend", __FILE__, __LINE__);
}

// Not engine::srgbByteToLinear: ImGui's colours are floats, which rounding
// to a byte first would change.
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// ImGui's colours are sRGB values meant for a UNORM target; the swapchain
// is sRGB and encodes what is written, so they are decoded once here.
void linearizeStyle(ImGuiStyle& style) {
    for (ImVec4& colour : style.Colors) {
        colour.x = srgbToLinear(colour.x);
        colour.y = srgbToLinear(colour.y);
        colour.z = srgbToLinear(colour.z);
    }
}

template <typename Enum>
void choiceCombo(const char* label, Enum& value, const std::vector<std::pair<std::string, Enum>>& names) {
    if (!ImGui::BeginCombo(label, cli::nameOf(value).c_str())) return;
    for (const auto& [name, v] : names)
        if (ImGui::Selectable(name.c_str(), v == value)) value = v;
    ImGui::EndCombo();
}

}  // namespace

Overlay::Overlay(const engine::Context& context, const Window& window, VkRenderPass renderPass, uint32_t framesInFlight)
    : context_(context) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    linearizeStyle(ImGui::GetStyle());
    // Chains to the window's own callbacks, installed before.
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);

    // One set for the font texture is all the backend allocates.
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    pool_ = engine::createDescriptorPool(context.device(), 1, {&size, 1},
                                         VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT);

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physicalDevice();
    info.Device = context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = pool_.get();
    info.Subpass = 0;
    // ImageCount sizes the backend's ring of vertex buffers, one used per
    // frame: it must cover the frames in flight (whose fences are waited
    // before a buffer comes round again), not the swapchain's images.
    info.MinImageCount = std::max(framesInFlight, 2u);
    info.ImageCount = info.MinImageCount;
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImGuiResult;
    ImGui_ImplVulkan_Init(&info, renderPass);

    engine::OneShotCommands commands(context);
    commands.run([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
    vkDeviceWaitIdle(context_.device());
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Overlay::wantsMouse() const { return shown_ && ImGui::GetIO().WantCaptureMouse; }
bool Overlay::wantsKeyboard() const { return shown_ && ImGui::GetIO().WantCaptureKeyboard; }

void Overlay::build(const OverlayModel& model, bool panel, bool help) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (panel) drawPanel(model);
    if (help) drawHelp();
    shown_ = panel || help;
    if (shown_) ImGui::Render();
    else ImGui::EndFrame();
}

void Overlay::record(VkCommandBuffer cmd) { ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd); }

void Overlay::drawPanel(const OverlayModel& m) {
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("reflect", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(m.scene.c_str());
    ImGui::Text("%zu triangles, %ux%u, %s", m.triangles, m.size.width, m.size.height, m.device.c_str());
    ImGui::Text("camera: %s", m.camera.c_str());
    if (m.animated && m.restPose) ImGui::Text("rest pose%s", *m.paused ? " (paused)" : "");
    else if (m.animated) ImGui::Text("time: %.2f s%s", m.sceneTime, *m.paused ? " (paused)" : "");


    ImGui::Separator();
    ImGui::Text("frame %.2f ms, median %.2f ms (%.1f fps)", m.frameMs, m.medianMs,
                m.medianMs > 0.0 ? 1000.0 / m.medianMs : 0.0);
    if (m.graph && !m.graph->empty()) {
        const float highest = *std::max_element(m.graph->begin(), m.graph->end());
        // A fixed floor keeps a steady 60 fps from looking like noise.
        ImGui::PlotLines("##frame-times", m.graph->data(), int(m.graph->size()), 0, "frame ms", 0.0f,
                         std::max(highest * 1.1f, 20.0f), ImVec2(300.0f, 60.0f));
    }
    if (m.budgetMs > 0.0)
        ImGui::Text("resolution %.0f%%, frame budget %.1f ms", 100.0 * m.resolutionScale, m.budgetMs);
    else
        ImGui::Text("resolution 100%% (no frame budget)");
    if (m.settings->reflections && m.coarseProbes > 0)
        ImGui::Text("probes: %u, %u texels a face (%u showing captures down to %u)", m.probes.count, m.probes.size,
                    m.coarseProbes, std::max(1u, m.probes.size >> m.coarsestProbeLevel));
    else
        ImGui::Text("probes: %u, %u texels a face%s", m.probes.count, m.probes.size,
                    m.settings->reflections ? "" : " (off)");
    if (m.probes.timings)
        ImGui::Text("GPU: deformation %.2f ms (%u primitives), %u probe face(s) %.2f ms, main pass %.2f ms, post pass "
                    "%.2f ms",
                    m.probes.timings->deformMs, m.probes.timings->posedPrimitives, m.probes.timings->probeFaces,
                    m.probes.timings->probeMs, m.probes.timings->mainMs, m.probes.timings->postMs);
    else
        ImGui::TextDisabled("GPU times: none yet (or no timestamps on this device)");

    ImGui::Separator();
    if (m.lightDirection)
        ImGui::Text("%s toward (%.2f, %.2f, %.2f)", m.light.c_str(), m.lightDirection->x, m.lightDirection->y,
                    m.lightDirection->z);
    else
        ImGui::TextUnformatted(m.light.c_str());

    ImGui::Separator();
    engine::RenderSettings& s = *m.settings;
    ImGui::Checkbox("normal maps (N)", &s.normalMaps);
    ImGui::SameLine();
    ImGui::Checkbox("reflections (R)", &s.reflections);
    ImGui::Checkbox("environment (B)", &s.environment);
    ImGui::SameLine();
    ImGui::Checkbox("pause (Space)", m.paused);
    ImGui::Checkbox("FXAA (X)", m.fxaa);
    if (m.animated && m.animationChoice && size_t(*m.animationChoice) < m.animations.size() &&
        ImGui::BeginCombo("animation (M)", m.animations[size_t(*m.animationChoice)].c_str())) {
        for (size_t i = 0; i < m.animations.size(); ++i)
            if (ImGui::Selectable(m.animations[i].c_str(), int(i) == *m.animationChoice)) *m.animationChoice = int(i);
        ImGui::EndCombo();
    }
    if (m.samples > 1) {
        ImGui::SameLine();
        ImGui::Text("after %ux multisampling", m.samples);
    }
    ImGui::SetNextItemWidth(180.0f);
    choiceCombo("debug view (G)", s.debugView, cli::debugViewNames());
    ImGui::SetNextItemWidth(180.0f);
    choiceCombo("tone mapping", s.tonemap, cli::tonemapNames());
    ImGui::SetNextItemWidth(180.0f);
    ImGui::SliderFloat("exposure (EV)", &s.exposure, -8.0f, 8.0f, "%.1f");

    if (!m.message.empty()) {
        ImGui::Separator();
        ImGui::PushTextWrapPos(420.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.2f, 1.0f), "%s", m.message.c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::TextDisabled("H: keys   Tab: hide this panel");
    ImGui::End();
}

void Overlay::drawHelp() {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkSize.x - 10.0f, 10.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("keys", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
    if (ImGui::BeginTable("bindings", 2)) {
        auto row = [](const char* input, const char* what) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(input);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(what);
        };
        for (const KeyBinding& binding : keyBindings())
            if (binding.keyName) row(binding.keyName, binding.what);
        for (const HelpLine& line : movementHelp()) row(line.input, line.what);
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace viewer
