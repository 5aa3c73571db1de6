#pragma once
// An offscreen target: the single-sample colour image that is read back or
// blitted, with a depth buffer and, for multisampling, a multisampled colour
// image that resolves into it. With a post filter the main pass draws a
// scene image of its own instead, which the post pass filters into the
// colour image.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
// The same bytes as kColorFormat, unconverted: how the post pass reads the
// encoded values and writes values it has encoded itself.
constexpr VkFormat kColorBytesFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// What happens between the main pass and the colour image.
enum class PostFilter {
    None,        // the main pass draws (or resolves into) the colour image itself
    Fxaa,        // FXAA filters a scene image of the output's size into it
    Supersample, // a scene image `supersampling` times as wide and as high is averaged down into it
};

class RenderTarget {
public:
    // supersampling: 2 to 8 with PostFilter::Supersample (then each output
    // pixel is the linear-light mean of supersampling^2 scene texels), else 1.
    RenderTarget(const Context& context, uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
                 PostFilter filter = PostFilter::None, uint32_t supersampling = 1);

    uint32_t width() const { return width_; }  // of the colour image, the result
    uint32_t height() const { return height_; }
    VkSampleCountFlagBits samples() const { return samples_; }
    PostFilter postFilter() const { return filter_; }
    uint32_t supersampling() const { return supersampling_; }
    // What the main pass draws: the colour image, or the scene image.
    uint32_t sceneWidth() const { return width_ * supersampling_; }
    uint32_t sceneHeight() const { return height_ * supersampling_; }
    // The part of the scene image the main pass draws at `resolutionScale`
    // (RenderSettings): all of it, except with FXAA below full resolution.
    VkExtent2D drawnExtent(float resolutionScale) const;
    const GpuImage& color() const { return color_; }           // single-sample, the result
    const GpuImage& multisampled() const { return msaaColor_; }  // empty unless samples > 1
    const GpuImage& depth() const { return depth_; }
    // With a post filter (else empty): the scene image (kColorFormat, its
    // view converting), its kColorBytesFormat view, and the colour image's.
    const GpuImage& scene() const { return scene_; }
    VkImageView sceneBytesView() const { return sceneBytes_.get(); }
    VkImageView colorBytesView() const { return colorBytes_.get(); }
    // With FXAA (else empty): the edge pixels its first pass finds, for its
    // second (laid out as shader_interface.h's FxaaEdgeListHeader says).
    const Buffer& edgeList() const { return edgeList_; }

private:
    uint32_t width_, height_;
    VkSampleCountFlagBits samples_;
    PostFilter filter_;
    uint32_t supersampling_;
    GpuImage color_;
    GpuImage scene_;
    GpuImage msaaColor_;
    GpuImage depth_;
    Buffer edgeList_;
    ImageView sceneBytes_;
    ImageView colorBytes_;
};

// The highest supported sample count not above `wanted` (a power of two).
VkSampleCountFlagBits supportedSampleCount(const Context& context, uint32_t wanted);

}  // namespace engine
