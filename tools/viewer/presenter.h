#pragma once
// Frames in flight between the renderer and the window. Each frame slot has
// its own command buffer and fence (engine::FramesInFlight), acquire
// semaphore and offscreen target; the renderer draws into the target, which
// is blitted to the acquired window image (window_images.h), the overlay is
// drawn over it in a render pass, and the image is shown. What the window
// shows is therefore the renderer's image byte for byte (plus the overlay):
// what the headless CLI writes.
//
// Out-of-date and suboptimal swapchains and size changes recreate the
// window images and the targets; a minimised window has none until it
// returns.

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/image/image_io.h"
#include "reflect/output/readback.h"
#include "reflect/passes/frames_in_flight.h"
#include "reflect/passes/render_target.h"
#include "reflect/passes/renderer.h"
#include "reflect/vulkan/resources.h"
#include "viewer_options.h"
#include "window.h"
#include "window_images.h"

namespace viewer {

using engine::Semaphore;
using RenderPass = engine::DeviceObject<VkRenderPass, vkDestroyRenderPass>;
using Framebuffer = engine::DeviceObject<VkFramebuffer, vkDestroyFramebuffer>;

class Presenter {
public:
    static constexpr uint32_t kFramesInFlight = engine::Renderer::kFramesInFlight;

    Presenter(const engine::Context& context, Window& window, PresentMode mode, PresentPath path,
              VkSampleCountFlagBits samples, engine::PostFilter filter);
    ~Presenter();  // waits for the device
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    struct Frame {
        VkCommandBuffer cmd;                // recording; the renderer's commands go first
        uint32_t slot;                      // < kFramesInFlight, for Renderer::record
        const engine::RenderTarget& target;  // the window images' size
    };
    // Waits until the next slot is free and an image is acquired. Nothing
    // when there is nothing to draw into this time (a minimised window, or a
    // swapchain that had to be made anew: try again next iteration).
    std::optional<Frame> begin();
    // After the renderer has recorded: blit, `overlay` (may be empty) inside
    // overlayRenderPass(), a readback of the finished image when `readBack`,
    // then submit and present.
    void end(const std::function<void(VkCommandBuffer)>& overlay, bool readBack);

    // Readbacks whose frames have finished, oldest first. They show the
    // window's image as presented, or, where the surface forbids reading
    // its images, the renderer's image (without the overlay).
    std::deque<engine::Pixels>& finishedReadbacks();

    // The targets of the frames from now on filter with `filter` (None or
    // Fxaa); a change waits for the device and makes them anew.
    void setPostFilter(engine::PostFilter filter);

    VkRenderPass overlayRenderPass() const { return renderPass_.get(); }
    VkExtent2D extent() const { return images_->extent(); }
    PresentPath path() const { return path_; }  // Swapchain or X11Shm
    uint64_t recreations() const { return recreations_; }
    void waitIdle();

private:
    struct Slot {
        Semaphore acquired;
        std::unique_ptr<engine::RenderTarget> target;
        std::unique_ptr<engine::Readback> readback;  // pending until the fence signals
    };
    bool recreate();
    void createRenderPass();
    void collectReadback(Slot& slot);
    void makeTargets();

    const engine::Context& context_;
    Window& window_;
    VkSampleCountFlagBits samples_;
    engine::PostFilter filter_;
    PresentPath path_;  // the one chosen: never Auto
    std::unique_ptr<WindowImages> images_;
    RenderPass renderPass_;
    std::vector<Framebuffer> framebuffers_;  // per window image
    std::vector<Semaphore> rendered_;        // per window image: what showing it waits on
    engine::FramesInFlight frames_;
    std::array<Slot, kFramesInFlight> slots_;  // what else each of frames_'s slots has
    uint32_t imageIndex_ = 0;    // the image acquired for it
    bool stale_ = true;          // the window images must be made (anew) before the next frame
    uint64_t recreations_ = 0;
    glm::uvec2 sizeAtRecreation_{0};
    std::deque<engine::Pixels> readbacks_;
};

}  // namespace viewer
