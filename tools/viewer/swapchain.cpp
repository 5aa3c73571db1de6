#include "swapchain.h"

#include <algorithm>
#include <string>

#include "reflect/base/error.h"
#include "reflect/base/fault_injection.h"
#include "reflect/passes/frames_in_flight.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"

namespace viewer {
namespace {

VkPresentModeKHR vulkanMode(PresentMode mode) {
    switch (mode) {
        case PresentMode::Fifo: return VK_PRESENT_MODE_FIFO_KHR;
        case PresentMode::FifoRelaxed: return VK_PRESENT_MODE_FIFO_RELAXED_KHR;
        case PresentMode::Mailbox: return VK_PRESENT_MODE_MAILBOX_KHR;
        case PresentMode::Immediate: return VK_PRESENT_MODE_IMMEDIATE_KHR;
    }
    return VK_PRESENT_MODE_FIFO_KHR;
}

SwapStatus statusOf(VkResult result, const char* what) {
    if (result == VK_SUCCESS) return SwapStatus::Ok;
    if (result == VK_SUBOPTIMAL_KHR) return SwapStatus::Suboptimal;
    if (result == VK_ERROR_OUT_OF_DATE_KHR) return SwapStatus::OutOfDate;
    // Nothing can be drawn into the window again; the run ends.
    if (result == VK_ERROR_SURFACE_LOST_KHR)
        throw engine::Error(std::string("the window was lost (") + what + " gave VK_ERROR_SURFACE_LOST_KHR)");
    engine::throwVulkanError(result, what, __FILE__, __LINE__);
}

}  // namespace

Swapchain::Swapchain(const engine::Context& context, VkSurfaceKHR surface, PresentMode mode)
    : context_(context), surface_(surface), mode_(mode) {
    try {
        VkBool32 supported = VK_FALSE;
        VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(), surface_,
                                                             &supported));
        if (!supported)
            throw engine::Error("the Vulkan device " + context.deviceName() + " cannot present to this window");

        uint32_t count = 0;
        VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(), surface_, &count, nullptr));
        std::vector<VkPresentModeKHR> modes(count);
        VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(), surface_, &count, modes.data()));
        if (std::find(modes.begin(), modes.end(), vulkanMode(mode)) == modes.end()) {
            std::string offered;
            for (PresentMode m : {PresentMode::Fifo, PresentMode::FifoRelaxed, PresentMode::Mailbox, PresentMode::Immediate})
                if (std::find(modes.begin(), modes.end(), vulkanMode(m)) != modes.end())
                    offered += (offered.empty() ? "" : ", ") + std::string(nameOf(m));
            throw engine::Error(std::string("--present-mode ") + nameOf(mode) + ": the device offers " + offered);
        }

        VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface_, &count, nullptr));
        std::vector<VkSurfaceFormatKHR> formats(count);
        VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface_, &count, formats.data()));
        // The renderer's image is sRGB-encoded; an sRGB swapchain lets a blit
        // carry it over unchanged (decode and re-encode round-trip exactly).
        for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
            for (const VkSurfaceFormatKHR& f : formats)
                if (format_ == VK_FORMAT_UNDEFINED && f.format == wanted &&
                    f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                    format_ = f.format;
                    colorSpace_ = f.colorSpace;
                }
        if (format_ == VK_FORMAT_UNDEFINED)
            throw engine::Error("the window offers no 8-bit sRGB swapchain format (B8G8R8A8_SRGB or R8G8B8A8_SRGB)");
    } catch (...) {
        vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
        throw;
    }
}

Swapchain::~Swapchain() {
    destroyViews();
    if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
    vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

void Swapchain::destroyViews() {
    views_.clear();
    images_.clear();
}

bool Swapchain::recreate(glm::uvec2 fallback) {
    VkDevice device = context_.device();
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size
        extent.width = std::clamp(fallback.x, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(fallback.y, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    destroyViews();
    if (extent.width == 0 || extent.height == 0) {
        if (swapchain_) vkDestroySwapchainKHR(device, swapchain_, nullptr);
        swapchain_ = VK_NULL_HANDLE;
        extent_ = {0, 0};
        return false;
    }

    const VkImageUsageFlags required = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if ((caps.supportedUsageFlags & required) != required)
        throw engine::Error("the window's swapchain images cannot be blitted to and drawn on");
    readable_ = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

    // One image more than the minimum, so that acquiring rarely waits for
    // the presentation engine to let go of one.
    uint32_t minImageCount = caps.minImageCount + 1;
    if (caps.maxImageCount) minImageCount = std::min(minImageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = minImageCount;
    info.imageFormat = format_;
    info.imageColorSpace = colorSpace_;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = required | (readable_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                            ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                            : caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    for (VkCompositeAlphaFlagBitsKHR alpha :
         {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
          VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (caps.supportedCompositeAlpha & alpha) {
            info.compositeAlpha = alpha;
            break;
        }
    info.presentMode = vulkanMode(mode_);
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSwapchainKHR(device, &info, nullptr, &created));
    if (swapchain_) vkDestroySwapchainKHR(device, swapchain_, nullptr);
    swapchain_ = created;
    extent_ = extent;

    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &count, images_.data()));
    for (VkImage image : images_) {
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format_;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        views_.push_back(engine::createImageView(device, viewInfo));
    }
    return true;
}

SwapStatus Swapchain::acquire(VkSemaphore available, uint32_t& imageIndex) {
    const VkResult result =
        engine::faultInjected(engine::Fault::SurfaceLost)
            ? VK_ERROR_SURFACE_LOST_KHR
            : vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX, available, VK_NULL_HANDLE, &imageIndex);
    return statusOf(result, "vkAcquireNextImageKHR");
}

SwapStatus Swapchain::finish(engine::FramesInFlight& frames, uint32_t imageIndex, ImageUse use, VkSemaphore available,
                             VkSemaphore rendered) {
    // Into the presentable layout before the semaphore signal, whose stages
    // are this barrier's second scope.
    constexpr VkPipelineStageFlags2 kImageStages =
        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    engine::imageBarrier(frames.commandBuffer(), {images_[imageIndex], use.layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                                                  use.stage, use.access, kImageStages, VK_ACCESS_2_NONE});
    const engine::SemaphoreAtStages acquired{available, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT};
    const engine::SemaphoreAtStages done{rendered, kImageStages};
    frames.submit({&acquired, 1}, {&done, 1});

    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &rendered;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &imageIndex;
    return statusOf(vkQueuePresentKHR(context_.queue(), &info), "vkQueuePresentKHR");
}

}  // namespace viewer
