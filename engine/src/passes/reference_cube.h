#pragma once
// A reference capture's cube map: RGBA16F, one level (the naive reference
// has no mip chain), six 2D views to render into, and the descriptor set
// (environment layout) that samples it.

#include <array>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "passes/environment_binding.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

class ReferenceCube {
public:
    ReferenceCube(const Context& context, uint32_t size, VkDescriptorSetLayout environmentLayout, VkSampler sampler);

    uint32_t size() const { return cube_.desc().width; }
    VkImageView faceView(int face) const { return faceViews_[face].get(); }
    VkDescriptorSet set() const { return binding_.set(); }

    // The faces become colour attachments once earlier reads are done.
    void beginCapture(VkCommandBuffer cmd) const;
    // The faces written are made ready for fragment shaders.
    void finishCapture(VkCommandBuffer cmd) const;

private:
    GpuImage cube_;
    std::array<ImageView, 6> faceViews_;
    EnvironmentBinding binding_;
};

}  // namespace engine
