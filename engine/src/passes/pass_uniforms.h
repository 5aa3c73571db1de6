#pragma once
// The uniforms of every pass of a frame (set kFrameSet), in one host-visible
// buffer: for each frame slot, the main pass, then six faces per probe. This
// class alone knows that layout; a dynamic offset picks a pass's uniforms.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"
#include "upload/shader_types.h"

namespace engine {

class Context;

// Layouts made by this call are identically defined, and so compatible.
DescriptorSetLayout createFrameSetLayout(VkDevice device);

class PassUniforms {
public:
    static constexpr uint32_t kMainPass = 0;
    static uint32_t probeFacePass(uint32_t probe, uint32_t face) { return 1 + 6 * probe + face; }

    PassUniforms(const Context& context, uint32_t frameSlots, uint32_t probes);

    // Only into a slot that no submitted frame still reads.
    void write(uint32_t slot, uint32_t pass, const gpu::FrameUniforms& uniforms);
    void bind(VkCommandBuffer cmd, VkPipelineLayout layout, uint32_t slot, uint32_t pass) const;

private:
    VkDeviceSize offset(uint32_t slot, uint32_t pass) const { return (VkDeviceSize(slot) * passesPerSlot_ + pass) * stride_; }

    uint32_t passesPerSlot_;
    VkDeviceSize stride_;
    DescriptorSetLayout layout_;
    Buffer buffer_;
    DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace engine
