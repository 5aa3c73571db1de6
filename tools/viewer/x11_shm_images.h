#pragma once
// Frames shown through X shared memory (MIT-SHM), put by the viewer itself.
//
// Mesa's software presentation (lavapipe) uses MIT-SHM only where the X
// server also offers DRI3. Without it (Xvfb, Xvnc), every frame travels
// through the X socket as one 3.5 MiB request at 1280x720, which costs the
// two processes about 20 ms of CPU a frame, on the cores that also render.
// Here each frame is copied into a shared segment the server has attached,
// then put with XShmPutImage: about 1 ms.
//
// The window's one image is an ordinary device image in the renderer's
// byte order (R8G8B8A8_SRGB), so that the presenter copies the rendered
// image into it rather than blitting (a blit on lavapipe is a draw, some
// 3 ms at 1280x720; a copy is a memcpy). finish() copies it into host
// memory, waits for the device, moves the rows into the segment in the X
// visual's byte order (BGRX), and puts it, waiting for the server to have
// read it (XSync). One image is enough: when finish()
// returns, the image and the segment are free again. (Mesa's presentation
// waits for the device too: on a CPU device, frames in flight overlap only
// their recording.)

#include <memory>
#include <optional>
#include <string>

#include "window.h"
#include "window_images.h"

namespace engine {
class Context;
}

namespace viewer {

class X11ShmImages final : public WindowImages {
public:
    // Why `window` cannot be served so (no MIT-SHM, a remote server, a
    // visual other than 24-bit BGRX in 32-bit pixels), else nothing.
    static std::optional<std::string> unsuitable(const X11Window& window);
    // Whether Mesa presents to this X server without MIT-SHM (no DRI3).
    static bool serverLacksDri3(const X11Window& window);

    X11ShmImages(const engine::Context& context, const X11Window& window);
    ~X11ShmImages() override;  // the device must be idle
    X11ShmImages(const X11ShmImages&) = delete;
    X11ShmImages& operator=(const X11ShmImages&) = delete;

    bool recreate(glm::uvec2 size) override;
    // Never waits and signals nothing: finish() leaves the image free.
    SwapStatus acquire(VkSemaphore available, uint32_t& imageIndex) override;
    SwapStatus finish(engine::FramesInFlight& frames, uint32_t imageIndex, ImageUse use, VkSemaphore available,
                      VkSemaphore rendered) override;

    VkFormat format() const override { return VK_FORMAT_R8G8B8A8_SRGB; }
    VkExtent2D extent() const override { return extent_; }
    uint32_t imageCount() const override { return 1; }
    VkImage image(uint32_t i) const override;
    VkImageView view(uint32_t i) const override;
    bool readable() const override { return true; }

private:
    struct Image;  // the device image, its host copy and its shared segment

    const engine::Context& context_;
    X11Window window_;
    void* gc_ = nullptr;  // the X graphics context the puts use
    VkExtent2D extent_{0, 0};
    std::unique_ptr<Image> image_;  // none while the window has no area
};

}  // namespace viewer
