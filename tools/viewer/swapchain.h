#pragma once
// The window's surface and swapchain: an sRGB format (so that blitting the
// renderer's sRGB image keeps its bytes), the present mode asked for, and
// recreation for a new size. Images may be read back when the surface
// allows it, so that screenshots are what was presented.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"
#include "viewer_options.h"

namespace engine {
class Context;
}

namespace viewer {

enum class SwapStatus { Ok, Suboptimal, OutOfDate };

class Swapchain {
public:
    // Takes ownership of `surface`; throws engine::Error when the device's
    // queue cannot present to it, or `mode` is not offered.
    Swapchain(const engine::Context& context, VkSurfaceKHR surface, PresentMode mode);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // For the surface's current size (`fallback` where the surface leaves it
    // to the application). The device must be idle. False when the surface
    // has no area (a minimised window): there is then no swapchain.
    bool recreate(glm::uvec2 fallback);

    SwapStatus acquire(VkSemaphore signal, uint32_t& imageIndex);
    SwapStatus present(VkSemaphore wait, uint32_t imageIndex);

    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    VkImage image(uint32_t i) const { return images_[i]; }
    VkImageView view(uint32_t i) const { return views_[i].get(); }
    bool readable() const { return readable_; }  // images can be transfer sources

private:
    void destroyViews();

    const engine::Context& context_;
    VkSurfaceKHR surface_;
    PresentMode mode_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{0, 0};
    bool readable_ = false;
    std::vector<VkImage> images_;
    std::vector<engine::ImageView> views_;
};

}  // namespace viewer
