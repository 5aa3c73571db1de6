#pragma once
// An offscreen target: the single-sample colour image that is read back or
// blitted, with a depth buffer and, for multisampling, a multisampled colour
// image that resolves into it.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

class RenderTarget {
public:
    RenderTarget(const Context& context, uint32_t width, uint32_t height, VkSampleCountFlagBits samples);

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    VkSampleCountFlagBits samples() const { return samples_; }
    const GpuImage& color() const { return color_; }           // single-sample, the result
    const GpuImage& multisampled() const { return msaaColor_; }  // empty unless samples > 1
    const GpuImage& depth() const { return depth_; }

private:
    uint32_t width_, height_;
    VkSampleCountFlagBits samples_;
    GpuImage color_;
    GpuImage msaaColor_;
    GpuImage depth_;
};

// The highest supported sample count not above `wanted` (a power of two).
VkSampleCountFlagBits supportedSampleCount(const Context& context, uint32_t wanted);

}  // namespace engine
