#include "reflect/output/readback.h"

#include <cstring>

#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"

namespace engine {

Readback::Readback(const Context& context, uint32_t width, uint32_t height)
    : width_(width), height_(height),
      // Rows padded to the device's preferred copy pitch; pixels() repacks them.
      rowPitch_([&] {
          uint32_t align = uint32_t(std::max<VkDeviceSize>(context.properties().limits.optimalBufferCopyRowPitchAlignment, 4));
          return (width * 4 + align - 1) / align * align;
      }()),
      buffer_(context, VkDeviceSize(rowPitch_) * height, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true) {}

void Readback::record(VkCommandBuffer cmd, VkImage image) {
    VkBufferImageCopy region{};
    region.bufferRowLength = rowPitch_ / 4;  // in texels
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width_, height_, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.handle(), 1, &region);
    copiedToHostBarrier(cmd, buffer_.handle());
}

Pixels Readback::pixels() const {
    Pixels p;
    p.width = width_;
    p.height = height_;
    p.rgba.resize(size_t(width_) * height_ * 4);
    const auto* src = static_cast<const uint8_t*>(buffer_.mapped());
    for (uint32_t y = 0; y < height_; ++y)
        std::memcpy(&p.rgba[size_t(y) * width_ * 4], src + size_t(y) * rowPitch_, size_t(width_) * 4);
    return p;
}

}  // namespace engine
