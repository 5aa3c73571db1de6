#include "reflect/passes/render_target.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "reflect/base/error.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "upload/shader_types.h"

namespace engine {
namespace {

ImageView bytesView(const Context& context, const GpuImage& image) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image.handle();
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = kColorBytesFormat;
    info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    return createImageView(context.device(), info);
}

}  // namespace

RenderTarget::RenderTarget(const Context& context, uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
                           PostFilter filter, uint32_t supersampling)
    : width_(width), height_(height), samples_(samples), filter_(filter), supersampling_(supersampling) {
    const bool supersampled = filter == PostFilter::Supersample;
    if (supersampled ? supersampling < 2 || supersampling > 8 : supersampling != 1)
        throw Error("supersampling " + std::to_string(supersampling) +
                    (supersampled ? " is outside 2 to 8" : " needs PostFilter::Supersample"));
    const auto& limits = context.properties().limits;
    auto outside = [&](uint32_t w, uint32_t h) {
        return w == 0 || h == 0 || w > limits.maxFramebufferWidth || h > limits.maxFramebufferHeight;
    };
    const std::string supported = " is outside what the device supports (1x1 to " +
                                  std::to_string(limits.maxFramebufferWidth) + "x" +
                                  std::to_string(limits.maxFramebufferHeight) + ")";
    if (outside(width, height))
        throw Error("output size " + std::to_string(width) + "x" + std::to_string(height) + supported);
    // 64-bit: a large output times the factor must not wrap round into range.
    const uint64_t sceneW = uint64_t(width) * supersampling, sceneH = uint64_t(height) * supersampling;
    if (supersampled && (sceneW > limits.maxFramebufferWidth || sceneH > limits.maxFramebufferHeight))
        throw Error("supersampled size " + std::to_string(sceneW) + "x" + std::to_string(sceneH) + " (" +
                    std::to_string(supersampling) + " x " + std::to_string(width) + "x" + std::to_string(height) + ")" +
                    supported);

    // The post pass reads the scene image's bytes and writes encoded values
    // into the colour image's: both take a second, unconverting view. FXAA
    // copies the scene image into the colour image and stores its edge
    // pixels into that view, as its upscale (a compute pass) stores every pixel.
    const bool post = filter != PostFilter::None;
    const bool fxaa = filter == PostFilter::Fxaa;
    ImageDesc color;
    color.format = kColorFormat;
    color.width = width;
    color.height = height;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    color.mutableFormat = post;
    if (fxaa) {
        color.usage |= VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        color.extendedUsage = true;
    }
    color_ = GpuImage(context, color);

    ImageDesc scene = color;
    scene.extendedUsage = false;
    scene.width = sceneWidth();
    scene.height = sceneHeight();
    scene.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    if (fxaa) scene.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (post) {
        scene_ = GpuImage(context, scene);
        sceneBytes_ = bytesView(context, scene_);
        colorBytes_ = bytesView(context, color_);
    }

    if (samples != VK_SAMPLE_COUNT_1_BIT) {
        ImageDesc msaa = scene;
        msaa.samples = samples;
        msaa.mutableFormat = false;
        msaa.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
        msaaColor_ = GpuImage(context, msaa);
    }

    ImageDesc depth;
    depth.format = kDepthFormat;
    depth.width = sceneWidth();
    depth.height = sceneHeight();
    depth.samples = samples;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    depth_ = GpuImage(context, depth);
    if (fxaa) {
        // Room for every pixel (an image of noise is all edges), each listed
        // as 16-bit coordinates, and bound whole as one storage buffer.
        const std::string size = std::to_string(width) + "x" + std::to_string(height);
        if (width > 0xffff || height > 0xffff) throw Error("FXAA's output size " + size + " is over 65535 on a side");
        const VkDeviceSize bytes = sizeof(gpu::FxaaEdgeListHeader) + VkDeviceSize(width) * height * sizeof(uint32_t);
        if (bytes > limits.maxStorageBufferRange)
            throw Error("FXAA's edge list for " + size + " pixels needs " + std::to_string(bytes) +
                        " bytes, more than the device's largest storage buffer (" +
                        std::to_string(limits.maxStorageBufferRange) + ")");
        // Memory of its own: a frame writes only the list's start, so in a
        // shared block each target that a resize makes would touch new pages
        // there, where freed memory of its own returns to the heap for the next.
        edgeList_ = Buffer(
            context, bytes,
            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
            false, BufferLifetime::Transient);
    }
}

VkSampleCountFlagBits supportedSampleCount(const Context& context, uint32_t wanted) {
    const auto& limits = context.properties().limits;
    VkSampleCountFlags supported = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    for (uint32_t count = 64; count > 1; count >>= 1)
        if (count <= wanted && (supported & count)) return VkSampleCountFlagBits(count);
    return VK_SAMPLE_COUNT_1_BIT;
}

VkExtent2D RenderTarget::drawnExtent(float resolutionScale) const {
    const float scale = std::isfinite(resolutionScale) ? std::clamp(resolutionScale, 0.25f, 1.0f) : 1.0f;
    if (filter_ != PostFilter::Fxaa || scale >= 1.0f) return {sceneWidth(), sceneHeight()};
    const auto scaled = [&](uint32_t side) { return std::max(1u, uint32_t(std::lround(float(side) * scale))); };
    return {scaled(width_), scaled(height_)};
}

}  // namespace engine
