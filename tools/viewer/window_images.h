#pragma once
// The images the presenter draws a frame into and how a finished one
// reaches the window: a Vulkan swapchain (swapchain.h), or, for a CPU
// device on an X server that Mesa can only send frames to through the X
// socket, shared-memory images the viewer puts itself (x11_shm_images.h).

#include <cstdint>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

namespace engine {
class FramesInFlight;
}

namespace viewer {

enum class SwapStatus { Ok, Suboptimal, OutOfDate };

// Where the recorded commands left an image.
struct ImageUse {
    VkImageLayout layout;
    VkPipelineStageFlags2 stage;
    VkAccessFlags2 access;
};

class WindowImages {
public:
    virtual ~WindowImages() = default;

    // For the window's current size (`fallback` where the window system
    // leaves it to the application). The device must be idle. False when
    // the window has no area (minimised): there are then no images.
    virtual bool recreate(glm::uvec2 fallback) = 0;
    // The next image to draw into. `available` is signalled when it may be
    // written (by transfers: the frame's first write to it must be one), and
    // `finish` makes the frame's submission wait for it.
    virtual SwapStatus acquire(VkSemaphore available, uint32_t& imageIndex) = 0;
    // Ends the frame's commands (the image was left as `use`), submits them
    // through `frames` and shows the image; `rendered` is for this image
    // alone until the next acquire of it.
    virtual SwapStatus finish(engine::FramesInFlight& frames, uint32_t imageIndex, ImageUse use, VkSemaphore available,
                              VkSemaphore rendered) = 0;

    virtual VkFormat format() const = 0;  // B8G8R8A8_SRGB or R8G8B8A8_SRGB
    virtual VkExtent2D extent() const = 0;
    virtual uint32_t imageCount() const = 0;
    virtual VkImage image(uint32_t i) const = 0;
    virtual VkImageView view(uint32_t i) const = 0;
    virtual bool readable() const = 0;  // images can be transfer sources
};

}  // namespace viewer
