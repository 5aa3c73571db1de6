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
#include "window_images.h"

namespace engine {
class Context;
}

namespace viewer {

class Swapchain final : public WindowImages {
public:
    // Takes ownership of `surface`; throws engine::Error when the device's
    // queue cannot present to it, or `mode` is not offered.
    Swapchain(const engine::Context& context, VkSurfaceKHR surface, PresentMode mode);
    ~Swapchain() override;
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    bool recreate(glm::uvec2 fallback) override;
    SwapStatus acquire(VkSemaphore available, uint32_t& imageIndex) override;
    // Into the presentable layout, submitted, and queued for presentation.
    SwapStatus finish(engine::FramesInFlight& frames, uint32_t imageIndex, ImageUse use, VkSemaphore available,
                      VkSemaphore rendered) override;

    VkFormat format() const override { return format_; }
    VkExtent2D extent() const override { return extent_; }
    uint32_t imageCount() const override { return uint32_t(images_.size()); }
    VkImage image(uint32_t i) const override { return images_[i]; }
    VkImageView view(uint32_t i) const override { return views_[i].get(); }
    bool readable() const override { return readable_; }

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
