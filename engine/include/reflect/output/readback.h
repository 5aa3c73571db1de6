#pragma once
// Copies a rendered image into host memory; the copy is recorded into the
// frame's own command buffer, so rendering and readback are one submission.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "reflect/image/image_io.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

class Readback {
public:
    Readback(const Context& context, uint32_t width, uint32_t height);

    // `image` (8 bits a channel, width x height) must be in TRANSFER_SRC_OPTIMAL.
    void record(VkCommandBuffer cmd, VkImage image);
    // After the submission has completed.
    Pixels pixels() const;
    // Row y as copied (4 bytes a texel, in the image's channel order), after
    // the submission has completed.
    const uint8_t* row(uint32_t y) const {
        return static_cast<const uint8_t*>(buffer_.mapped()) + size_t(y) * rowPitch_;
    }

private:
    uint32_t width_, height_;
    uint32_t rowPitch_;  // bytes per row in the buffer
    Buffer buffer_;
};

}  // namespace engine
