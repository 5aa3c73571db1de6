#include "viewer_app.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "camera_rig.h"
#include "common/scene_opening.h"
#include "common/tool_io.h"
#include "controls.h"
#include "dynamic_resolution.h"
#include "frame_stats.h"
#include "loaded_scene.h"
#include "overlay.h"
#include "presenter.h"
#include "reflect/base/error.h"
#include "reflect/image/image_io.h"
#include "reflect/passes/renderer.h"
#include "reflect/scene/animate.h"
#include "reflect/vulkan/context.h"
#include "window.h"

namespace viewer {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Before main(), once the program's libraries are loaded: what "first frame"
// in the exit line counts from.
const Clock::time_point kProgramStart = Clock::now();

constexpr double kMiB = 1024.0 * 1024.0;
// How long a loop that has nothing to draw waits for events, in seconds:
// long enough not to spin, short enough to notice a new swapchain at once.
constexpr double kRetryWait = 0.01;
// Tries (kRetryWait apart) a closing window gets to draw the frame for
// --screenshot before the run gives up on it.
constexpr uint32_t kClosingTries = 100;

// The scene's path, once the screenshot's destination is known to be
// writable: output problems are found before the work, not after it.
const fs::path& checkedScreenshot(const ViewerOptions& options, const fs::path& scene) {
    if (!options.screenshot.empty()) cli::requireWritableImage(options.screenshot);
    return scene;
}

void writeScreenshot(const fs::path& path, const engine::Pixels& pixels) {
    engine::writeImage(path, pixels);
    std::printf("screenshot: %s (%ux%u)\n", path.string().c_str(), pixels.width, pixels.height);
}

// Where one readback goes: the --screenshot file, a key's viewer-N.png, or
// both, when the key is pressed for the frame that ends the run.
struct ScreenshotRequest {
    fs::path final;  // empty: none
    fs::path key;    // empty: none
};

std::string windowTitle(const fs::path& scene) { return "reflect viewer: " + scene.filename().string(); }

// A scene with the material variant the command line names (before any
// window opens: a bad name fails fast).
engine::Scene withVariant(engine::Scene scene, const fs::path& path, const std::string& variant) {
    cli::applyVariant(scene, path, variant);
    return scene;
}

std::string animationLabel(const engine::Scene& scene, int animation) {
    const size_t count = scene.animations.size();
    if (animation == engine::kAllAnimations) return "all (" + std::to_string(count) + ")";
    const std::string& name = scene.animations[size_t(animation)].name;
    return std::to_string(animation + 1) + " of " + std::to_string(count) +
           (name.empty() ? "" : ": " + cli::quotedName(name));
}

// The first light as the overlay describes it: what it is and where it shines.
void describeLight(const engine::Scene& scene, OverlayModel& model) {
    model.lightDirection.reset();
    if (scene.lightInstances.empty()) {
        model.light = "light: the built-in key light, over the viewer's shoulder";
        return;
    }
    const engine::LightInstance& instance = scene.lightInstances.front();
    const engine::Light& light = scene.lights[size_t(instance.light)];
    const std::string name = light.name.empty() ? "" : " '" + light.name + "'";
    if (light.type == engine::Light::Type::Point) {
        const glm::vec3 p(instance.world[3]);
        char text[160];
        std::snprintf(text, sizeof text, "light: point%s at (%.2f, %.2f, %.2f)", name.c_str(), p.x, p.y, p.z);
        model.light = text;
        return;
    }
    model.light = std::string("light: ") + (light.type == engine::Light::Type::Spot ? "spot" : "directional") + name;
    model.lightDirection = glm::normalize(-glm::vec3(instance.world[2]));  // lights shine down their -Z
}

class Viewer {
public:
    explicit Viewer(const ViewerOptions& options);
    // Frames in flight may still use the scene, which goes first.
    ~Viewer() {
        if (context_) vkDeviceWaitIdle(context_->device());
    }
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    int run();

private:
    void handleInput(float seconds, float aspect);
    void act(Action action, float aspect);
    void stepAnimation(int step);
    void playAnimation(int animation);
    void open(const fs::path& path, float aspect);
    void pose();
    void takeScriptStep();
    OverlayModel overlayModel(const ProbeStatus& probes, VkExtent2D size);
    void fitToBudget(const engine::View& view, const ProbeStatus& probes, uint32_t slot, bool readBack);
    fs::path nextKeyScreenshot();
    void writeFinishedScreenshots();
    void printSummary() const;
    engine::PostFilter postFilter() const { return fxaa_ ? engine::PostFilter::Fxaa : engine::PostFilter::None; }

    const ViewerOptions& options_;
    fs::path scenePath_;
    // Read before the window and the device are made: a bad file fails fast,
    // and without a display.
    engine::Scene initialScene_;
    int initialAnimation_;
    Window window_;
    std::unique_ptr<engine::Context> context_;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    std::unique_ptr<engine::Renderer> renderer_;
    std::unique_ptr<Presenter> presenter_;
    std::unique_ptr<Overlay> overlay_;
    LoadedScene scene_;
    CameraRig camera_;

    engine::RenderSettings settings_;
    DynamicResolution resolution_;
    std::optional<engine::View> lastView_;  // the last frame's, to tell a moving camera
    std::array<float, Presenter::kFramesInFlight> scaleInSlot_;  // what each slot last drew at
    bool paused_ = false;
    bool fxaa_ = false;
    int panelAnimation_ = 0;  // the panel's choice: 0 all, then 1 + each animation
    bool showPanel_ = true, showHelp_ = false;
    double sceneTime_ = 0.0;
    std::optional<double> posedAt_;  // the time the scene was last posed at; none: never
    bool restPose_ = true;           // as loaded, not yet posed by its animations
    std::string message_;
    std::deque<ScreenshotRequest> screenshotQueue_;  // readbacks in flight, oldest first
    bool screenshotKey_ = false;
    uint32_t screenshotNumber_ = 0;  // the N of the last viewer-N.png taken or found there
    size_t scriptStepsDone_ = 0;     // a frame that is not drawn comes round again

    FrameStats frameStats_, deformStats_, probeStats_, probeFaceStats_, mainStats_, postStats_;
    double frameWorkMs_ = 0.0;  // the last frame's, from its slot and window image to handing it over
    float lastFrameScale_ = 1.0f;  // what the last frame was drawn at
    uint64_t counted_ = 0;     // frames toward --frames (drawn, or not drawn: see run())
    uint64_t presented_ = 0;
    double firstFrameMs_ = 0.0;  // from the program's start to the first frame's GPU work done
    uint64_t memoryAtQuarter_ = 0;
};

Viewer::Viewer(const ViewerOptions& options)
    : options_(options),
      scenePath_(cli::scenePath(options.scene)),
      initialScene_(withVariant(cli::readScene(checkedScreenshot(options, scenePath_), options.scene.sceneIndex,
                                               options.scene.confineFiles),
                                scenePath_, options.scene.variant)),
      initialAnimation_(cli::chooseAnimation(initialScene_, scenePath_, options.scene.animation)),
      window_(options.scene.width, options.scene.height, windowTitle(scenePath_)),
      settings_(options.scene.settings), paused_(options.pause),
      fxaa_(cli::setupOf(options.scene.antiAliasing).fxaa), showPanel_(options.overlay),
      sceneTime_(options.scene.time.value_or(0.0f)) {
    settings_.probeUpdate = options.probeUpdate;
    settings_.probeFacesPerFrame = options.probeFacesPerFrame;
    resolution_ = DynamicResolution(options.targetFps);
    scaleInSlot_.fill(1.0f);
    engine::ContextOptions contextOptions;
    contextOptions.instanceExtensions = Window::requiredInstanceExtensions();
    contextOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    contextOptions.validation = options.scene.validate;
    contextOptions.deviceIndex = options.scene.device;
    context_ = std::make_unique<engine::Context>(contextOptions);
    samples_ = engine::supportedSampleCount(*context_, cli::setupOf(options.scene.antiAliasing).samples);
    renderer_ = std::make_unique<engine::Renderer>(*context_, samples_);
    if (!options.scene.environment.empty()) renderer_->setPanorama(engine::readRadianceImage(options.scene.environment));
    presenter_ = std::make_unique<Presenter>(*context_, window_, options.presentMode, options.presentPath, samples_,
                                             postFilter());
    overlay_ = std::make_unique<Overlay>(*context_, window_, presenter_->overlayRenderPass(), Presenter::kFramesInFlight);
    scene_ = uploadScene(*context_, *renderer_, std::move(initialScene_), scenePath_, options.scene.upload,
                         options.scene.probes, settings_, window_.framebufferSize(), resolution_.enabled());
    scene_.animation = initialAnimation_;
    const glm::uvec2 size = window_.framebufferSize();
    camera_.reset(scene_.live->scene(), &options.scene, size.y ? float(size.x) / float(size.y) : 1.0f);
    // Paused without --time: the rest pose, as render shows without --time.
    if (paused_ && !options.scene.time) posedAt_ = sceneTime_;
}

// Dynamic resolution: this frame's scale and probe faces, from the time a
// recent frame took (with the scale it was drawn at) and from whether
// anything moves now (the camera, or animations playing). The times: the GPU
// phases of the frame this slot drew last and, where presentation waits for
// the frame (X shared memory) or there are no GPU times, the last frame's
// work, from getting its slot and window image to handing it over, which
// also holds recording, the presenter's copy and overlay and the wait. (A
// swapchain's waits are its pacing, not the frame's work.) Whichever says
// the frame costs more at full size decides. Only an FXAA target can draw
// below full size; a frame that is read back (a screenshot) is drawn whole.
void Viewer::fitToBudget(const engine::View& view, const ProbeStatus& probes, uint32_t slot, bool readBack) {
    const bool cameraMoved = lastView_ && (lastView_->view != view.view || lastView_->projection != view.projection);
    lastView_ = view;
    const bool moving = cameraMoved || (scene_.animated && !paused_);
    const engine::FrameTimings measured = probes.timings.value_or(engine::FrameTimings{});
    double frameMs = measured.deformMs + measured.probeMs + measured.mainMs + measured.postMs;
    float frameScale = scaleInSlot_[slot];
    const bool workCounts = presenter_->path() == PresentPath::X11Shm || !probes.timings;
    const auto atFullSize = [](double ms, float scale) { return ms / (double(scale) * double(scale)); };
    if (workCounts && frameWorkMs_ > 0.0 &&
        !(atFullSize(frameMs, frameScale) >= atFullSize(frameWorkMs_, lastFrameScale_))) {
        frameMs = frameWorkMs_;
        frameScale = lastFrameScale_;
    }
    if (fxaa_)
        resolution_.update(moving, std::chrono::duration<double>(Clock::now() - kProgramStart).count(), frameMs,
                           frameScale);
    else
        resolution_.reset();
    settings_.resolutionScale = readBack ? 1.0f : resolution_.scale();
    scaleInSlot_[slot] = lastFrameScale_ = settings_.resolutionScale;
    // Probes capture as much smaller as the main pass draws. A screenshot
    // takes every out-of-date face, at full size.
    settings_.probeCaptureLevel = readBack ? 0 : resolution_.probeCaptureLevel();
    // So do their meshes: what strays less than a drawn pixel looks the same.
    settings_.levelOfDetailPixels = settings_.resolutionScale < 1.0f ? DynamicResolution::kDetailPixels : 0.0f;
    const uint32_t faces =
        resolution_.probeFaces(options_.probeFacesPerFrame, 6 * probes.count, measured.probeFaces, measured.probeMs,
                               frameMs - measured.probeMs, scene_.live->probeSchedule().outOfDateFaces());
    settings_.probeFacesPerFrame = readBack ? 0 : faces;
}

void Viewer::pose() {
    if (!scene_.animated || (posedAt_ && *posedAt_ == sceneTime_)) return;
    engine::animateScene(scene_.live->scene(), float(sceneTime_), scene_.animation);
    posedAt_ = sceneTime_;
    restPose_ = false;
}

void Viewer::open(const fs::path& path, float aspect) {
    if (!isGltfPath(path)) {
        message_ = path.string() + ": not a glTF file (.gltf or .glb)";
        std::fprintf(stderr, "reflect-viewer: %s\n", message_.c_str());
        return;
    }
    engine::Scene scene;
    try {
        scene = cli::readScene(path, std::nullopt, options_.scene.confineFiles);
    } catch (const std::exception& e) {
        message_ = e.what();
        std::fprintf(stderr, "reflect-viewer: %s\n", e.what());
        return;
    }
    presenter_->waitIdle();  // frames in flight still draw the old scene
    try {
        LoadedScene next = uploadScene(*context_, *renderer_, std::move(scene), path, options_.scene.upload,
                                       probesForDroppedScene(options_.scene.probes), settings_,
                                       window_.framebufferSize(), resolution_.enabled());
        scene_ = std::move(next);
    } catch (const std::exception& e) {
        message_ = e.what();
        std::fprintf(stderr, "reflect-viewer: %s\n", e.what());
        return;
    }
    message_.clear();
    camera_.reset(scene_.live->scene(), nullptr, aspect);
    sceneTime_ = 0.0;
    posedAt_.reset();
    restPose_ = true;
    window_.setTitle(windowTitle(path));
}

// Through each animation alone, then all of them together, and round; the
// next one starts from the rest pose.
void Viewer::stepAnimation(int step) {
    if (!scene_.animated) return;
    const int choices = int(scene_.live->scene().animations.size()) + 1;  // all, then each
    const int current = scene_.animation + 1;
    playAnimation(((current + step) % choices + choices) % choices - 1);
}

void Viewer::playAnimation(int animation) {
    scene_.animation = animation;
    scene_.live->scene().nodes = scene_.restNodes;
    posedAt_.reset();
}

void Viewer::act(Action action, float aspect) {
    const engine::Scene& scene = scene_.live->scene();
    const auto& views = cli::debugViewNames();
    auto stepDebugView = [&](int step) {  // through all of them, "none" included, and round
        const int count = int(views.size());
        int i = 0;
        while (i < count && views[size_t(i)].second != settings_.debugView) ++i;
        settings_.debugView = views[size_t(((i + step) % count + count) % count)].second;
    };
    switch (action) {
        case Action::Quit: window_.requestClose(); break;
        case Action::ToggleHelp: showHelp_ = !showHelp_; break;
        case Action::ToggleOverlay: showPanel_ = !showPanel_; break;
        case Action::ToggleNormalMaps: settings_.normalMaps = !settings_.normalMaps; break;
        case Action::ToggleReflections: settings_.reflections = !settings_.reflections; break;
        case Action::ToggleEnvironment: settings_.environment = !settings_.environment; break;
        case Action::NextDebugView: stepDebugView(1); break;
        case Action::PreviousDebugView: stepDebugView(-1); break;
        case Action::ToggleFxaa: fxaa_ = !fxaa_; break;
        case Action::TogglePause: paused_ = !paused_; break;
        case Action::NextAnimation: stepAnimation(1); break;
        case Action::PreviousAnimation: stepAnimation(-1); break;
        case Action::Screenshot: screenshotKey_ = true; break;
        case Action::FrameScene: camera_.frameScene(scene, aspect); break;
        case Action::ToggleFly: camera_.toggleFly(scene, aspect); break;
        case Action::NextCamera:
        case Action::PreviousCamera:
            if (!camera_.stepSceneCamera(action == Action::NextCamera ? 1 : -1, scene, aspect))
                message_ = "this scene has no cameras of its own";
            break;
    }
}

void Viewer::handleInput(float seconds, float aspect) {
    WindowInput& input = window_.input();
    if (!input.drops.empty()) open(input.drops.back(), aspect);  // several at once: the last one
    if (!overlay_->wantsKeyboard())
        for (const KeyPress& press : input.keys)
            if (std::optional<Action> action = actionFor(press)) act(*action, aspect);

    CameraInput camera;
    const bool mouse = !overlay_->wantsMouse();
    camera.drag = input.cursorDelta;
    camera.rotating = mouse && window_.buttonDown(GLFW_MOUSE_BUTTON_LEFT);
    camera.panning = mouse && (window_.buttonDown(GLFW_MOUSE_BUTTON_RIGHT) || window_.buttonDown(GLFW_MOUSE_BUTTON_MIDDLE));
    camera.wheel = mouse ? input.wheel : 0.0f;
    if (!overlay_->wantsKeyboard()) {
        auto axis = [&](int positive, int negative) {
            return (window_.keyDown(positive) ? 1.0f : 0.0f) - (window_.keyDown(negative) ? 1.0f : 0.0f);
        };
        camera.fly = {axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q), axis(GLFW_KEY_W, GLFW_KEY_S)};
        camera.fast = window_.keyDown(GLFW_KEY_LEFT_SHIFT) || window_.keyDown(GLFW_KEY_RIGHT_SHIFT);
    }
    camera.seconds = seconds;
    camera.viewportHeight = float(std::max(presenter_->extent().height, 1u));
    camera_.update(camera, scene_.live->scene(), aspect);
    window_.clearInput();
}

OverlayModel Viewer::overlayModel(const ProbeStatus& probes, VkExtent2D size) {
    OverlayModel model;
    model.scene = scene_.path.filename().string();
    model.triangles = scene_.triangles;
    model.camera = camera_.describe(scene_.live->scene());
    model.device = context_->deviceName();
    model.size = size;
    model.frameMs = frameStats_.last();
    model.medianMs = frameStats_.median();
    model.graph = &frameStats_.graph();
    model.probes = probes;
    for (uint32_t p = 0; p < scene_.live->probeCount(); ++p) {
        const uint32_t level = scene_.live->probeSchedule().coarsestLevel(p);
        model.coarseProbes += level > 0;
        model.coarsestProbeLevel = std::max(model.coarsestProbeLevel, level);
    }
    model.resolutionScale = settings_.resolutionScale;
    model.budgetMs = resolution_.budgetMs();
    describeLight(scene_.live->scene(), model);
    model.sceneTime = sceneTime_;
    model.animated = scene_.animated;
    if (scene_.animated) {
        const engine::Scene& scene = scene_.live->scene();
        for (int a = engine::kAllAnimations; a < int(scene.animations.size()); ++a)
            model.animations.push_back(animationLabel(scene, a));
        model.animationChoice = &panelAnimation_;
    }
    model.restPose = restPose_;
    model.message = message_;
    model.settings = &settings_;
    model.paused = &paused_;
    model.fxaa = &fxaa_;
    model.samples = uint32_t(samples_);
    return model;
}

// The first viewer-N.png that is not there yet: a session keeps the files
// of the sessions before it.
fs::path Viewer::nextKeyScreenshot() {
    for (;;) {
        fs::path path = "viewer-" + std::to_string(++screenshotNumber_) + ".png";
        std::error_code error;  // a name that cannot be looked up is tried, and its failure said when written
        if (!fs::exists(path, error)) return path;
    }
}

void Viewer::writeFinishedScreenshots() {
    std::deque<engine::Pixels>& finished = presenter_->finishedReadbacks();
    while (!finished.empty() && !screenshotQueue_.empty()) {
        const ScreenshotRequest& request = screenshotQueue_.front();
        if (!request.key.empty()) {
            // A person's snapshot: a failure is said, and the session goes on.
            try {
                writeScreenshot(request.key, finished.front());
            } catch (const std::exception& e) {
                message_ = e.what();
                std::fprintf(stderr, "reflect-viewer: %s\n", e.what());
            }
        }
        // The run's result: a failure ends it (its directory was checked at the start).
        if (!request.final.empty()) writeScreenshot(request.final, finished.front());
        finished.pop_front();
        screenshotQueue_.pop_front();
    }
}

// --script-*: every kScriptInterval frames toward --frames, the next step,
// through the same paths as a person's resize, drop or key.
void Viewer::takeScriptStep() {
    if (counted_ == 0 || counted_ % kScriptInterval != 0) return;
    const size_t step = size_t(counted_ / kScriptInterval - 1);
    if (step < options_.scriptResize.size())
        window_.setClientSize(options_.scriptResize[step].x, options_.scriptResize[step].y);
    if (step != scriptStepsDone_) return;  // its drop and key were given when the frame first came round
    if (step < options_.scriptDrop.size()) window_.input().drops.push_back(options_.scriptDrop[step]);
    if (step < options_.scriptKeys.size()) window_.input().keys.push_back(options_.scriptKeys[step]);
    ++scriptStepsDone_;
}

int Viewer::run() {
    const std::optional<uint64_t> frames = options_.frames;
    auto lastFrameStart = Clock::now();
    bool firstFrame = true, finalShotTaken = false;
    // Why the last iteration drew nothing (none: it drew), for a --screenshot
    // that could not be taken.
    const char* notDrawn = nullptr;
    uint32_t closingTries = 0;
    for (;;) {
        // A closing window still draws one frame for --screenshot, which a
        // minimised one cannot: waiting for it to come back would never end.
        const bool closing = window_.shouldClose();
        if (closing && (options_.screenshot.empty() || finalShotTaken || presented_ == 0)) break;
        if (closing && window_.minimised()) {
            notDrawn = "the window was minimised";
            break;
        }
        if (closing && closingTries >= kClosingTries) break;
        if (frames && counted_ >= *frames) break;

        window_.pollEvents();
        takeScriptStep();
        if (window_.minimised()) {
            // Nothing to draw into: wait for the window to come back, but a
            // --frames run keeps counting so that it always ends.
            notDrawn = "the window was minimised";
            window_.waitEvents(frames ? kRetryWait : 0.25);
            if (frames) ++counted_;
            window_.clearInput();
            continue;
        }

        const auto now = Clock::now();
        const double realSeconds = std::chrono::duration<double>(now - lastFrameStart).count();
        const double seconds = frames ? kFixedTimeStep : std::min(realSeconds, 0.25);
        const VkExtent2D extent = presenter_->extent();
        const float aspect = extent.height ? float(extent.width) / float(extent.height) : 1.0f;
        handleInput(float(seconds), aspect);

        presenter_->setPostFilter(postFilter());  // X or the panel may have changed it
        std::optional<Presenter::Frame> frame = presenter_->begin();
        if (!frame) {
            // A new swapchain, or none for now: try again after a moment, not
            // at once. Counted like a minimised frame, for the same reason,
            // and a closing window only tries so often.
            notDrawn = "no window image could be acquired";
            window_.waitEvents(kRetryWait);
            if (frames) ++counted_;
            if (closing) ++closingTries;
            continue;
        }
        notDrawn = nullptr;
        const auto frameStart = Clock::now();
        if (!firstFrame) frameStats_.add(std::chrono::duration<double, std::milli>(frameStart - lastFrameStart).count());
        lastFrameStart = frameStart;
        firstFrame = false;

        // Of the frame this slot drew before, whose fence begin() waited for.
        const ProbeStatus probes{scene_.live->probeCount(), scene_.live->probeSize(), renderer_->timings(frame->slot)};
        if (probes.timings && presented_ >= Presenter::kFramesInFlight) {
            deformStats_.add(probes.timings->deformMs);
            probeStats_.add(probes.timings->probeMs);
            probeFaceStats_.add(probes.timings->probeFaces);
            mainStats_.add(probes.timings->mainMs);
            postStats_.add(probes.timings->postMs);
        }

        pose();
        const VkExtent2D size{frame->target.width(), frame->target.height()};
        const float frameAspect = float(size.width) / float(size.height);
        const engine::View view = camera_.view(scene_.live->scene(), frameAspect);

        const bool lastFrame = frames && counted_ + 1 == *frames;
        ScreenshotRequest shot;
        if (!options_.screenshot.empty() && (lastFrame || closing)) shot.final = options_.screenshot;
        if (screenshotKey_) shot.key = nextKeyScreenshot();
        screenshotKey_ = false;
        finalShotTaken = finalShotTaken || !shot.final.empty();
        const bool readBack = !shot.final.empty() || !shot.key.empty();
        fitToBudget(view, probes, frame->slot, readBack);

        panelAnimation_ = scene_.animation + 1;
        overlay_->build(overlayModel(probes, size), showPanel_, showHelp_);
        if (scene_.animated && panelAnimation_ != scene_.animation + 1) playAnimation(panelAnimation_ - 1);

        renderer_->record(frame->cmd, frame->slot, frame->target, *scene_.live, view, settings_);

        if (readBack) screenshotQueue_.push_back(std::move(shot));
        presenter_->end(showPanel_ || showHelp_ ? [&](VkCommandBuffer cmd) { overlay_->record(cmd); }
                                                : std::function<void(VkCommandBuffer)>(),
                        readBack);
        frameWorkMs_ = std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count();
        if (presented_ == 0) {
            // Once: the first frame is only there when the GPU has drawn it.
            presenter_->waitIdle();
            firstFrameMs_ = std::chrono::duration<double, std::milli>(Clock::now() - kProgramStart).count();
        }
        ++presented_;
        ++counted_;
        if (!paused_) sceneTime_ += seconds;
        if (options_.reportMemory && frames && counted_ == std::max<uint64_t>(*frames / 4, 1)) {
            memoryAtQuarter_ = residentMemoryBytes();
            std::printf("memory: frame %llu: %.1f MiB resident\n", (unsigned long long)counted_, memoryAtQuarter_ / kMiB);
        }
        writeFinishedScreenshots();
    }
    presenter_->waitIdle();
    writeFinishedScreenshots();
    if (!options_.screenshot.empty() && !finalShotTaken)
        throw engine::Error(options_.screenshot + ": not written: " +
                            (presented_ == 0 ? std::string("no frame was presented")
                                             : std::string("the last frame could not be captured") +
                                                   (notDrawn ? std::string(" (") + notDrawn + ")" : "")));

    if (options_.reportMemory) {
        const uint64_t end = residentMemoryBytes();
        std::printf("memory: frame %llu (last): %.1f MiB resident, %+.2f MiB since frame %llu\n",
                    (unsigned long long)counted_, end / kMiB, (double(end) - double(memoryAtQuarter_)) / kMiB,
                    (unsigned long long)std::max<uint64_t>(frames.value_or(4) / 4, 1));
    }
    printSummary();
    return cli::validationExitStatus(*context_, options_.scene.validate, "reflect-viewer");
}

void Viewer::printSummary() const {
    const double median = frameStats_.median();
    std::printf("reflect-viewer: %llu frames presented, %ux%u on %s, %s, median frame %.2f ms (%.1f fps)",
                (unsigned long long)presented_, presenter_->extent().width, presenter_->extent().height,
                context_->deviceName().c_str(),
                presenter_->path() == PresentPath::X11Shm ? "x11-shm" : nameOf(options_.presentMode), median,
                median > 0.0 ? 1000.0 / median : 0.0);
    if (probeStats_.count() && mainStats_.count())
        std::printf(", GPU median: deformation %.2f ms, probes %.2f ms (%.0f faces), main pass %.2f ms, post pass %.2f ms",
                    deformStats_.median(), probeStats_.median(), probeFaceStats_.median(), mainStats_.median(),
                    postStats_.median());
    std::printf(", %llu window image set(s) made, first frame %.0f ms\n", (unsigned long long)presenter_->recreations(),
                firstFrameMs_);
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace viewer
