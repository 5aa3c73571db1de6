#include "reflect/passes/render_target.h"

#include "reflect/base/error.h"
#include "reflect/vulkan/context.h"

namespace engine {

RenderTarget::RenderTarget(const Context& context, uint32_t width, uint32_t height, VkSampleCountFlagBits samples)
    : width_(width), height_(height), samples_(samples) {
    const auto& limits = context.properties().limits;
    if (width == 0 || height == 0 || width > limits.maxFramebufferWidth || height > limits.maxFramebufferHeight)
        throw Error("output size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is outside what the device supports (1x1 to " + std::to_string(limits.maxFramebufferWidth) +
                    "x" + std::to_string(limits.maxFramebufferHeight) + ")");

    ImageDesc color;
    color.format = kColorFormat;
    color.width = width;
    color.height = height;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    color_ = GpuImage(context, color);

    if (samples != VK_SAMPLE_COUNT_1_BIT) {
        ImageDesc msaa = color;
        msaa.samples = samples;
        msaa.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
        msaaColor_ = GpuImage(context, msaa);
    }

    ImageDesc depth;
    depth.format = kDepthFormat;
    depth.width = width;
    depth.height = height;
    depth.samples = samples;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    depth_ = GpuImage(context, depth);
}

VkSampleCountFlagBits supportedSampleCount(const Context& context, uint32_t wanted) {
    const auto& limits = context.properties().limits;
    VkSampleCountFlags supported = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    for (uint32_t count = 64; count > 1; count >>= 1)
        if (count <= wanted && (supported & count)) return VkSampleCountFlagBits(count);
    return VK_SAMPLE_COUNT_1_BIT;
}

}  // namespace engine
