#pragma once
// The post pass: the main pass's scene image into the target's colour image,
// by FXAA (FxaaPass, compute passes) or by supersampling's box filter
// (downsample.frag, a full-screen triangle), as the target's PostFilter says;
// or, where the main pass drew only a corner of an FXAA target's scene image
// (dynamic resolution), by an upscale (upscale.comp, a compute pass).

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "passes/fxaa_pass.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class RenderTarget;

class PostAaPass {
public:
    PostAaPass(const Context& context, uint32_t framesInFlight);

    // The scene image must be in SHADER_READ_ONLY_OPTIMAL (as the main pass
    // leaves it); on return the colour image is in TRANSFER_SRC_OPTIMAL.
    // `drawn`: what the main pass drew (RenderTarget::drawnExtent). Rewrites
    // frameSlot's descriptor set: only once the slot's last frame has
    // completed.
    void record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, VkExtent2D drawn) const;

private:
    void recordUpscale(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, VkExtent2D drawn) const;

    VkDevice device_;
    DescriptorSetLayout setLayout_;
    PipelineLayout layout_;
    GpuSampler sampler_;
    DescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;  // one per frame slot
    Pipeline downsample_;
    FxaaPass fxaa_;
    // The upscale's own.
    DescriptorSetLayout upscaleSetLayout_;
    PipelineLayout upscaleLayout_;
    DescriptorPool upscalePool_;
    std::vector<VkDescriptorSet> upscaleSets_;  // one per frame slot
    Pipeline upscale_;
};

}  // namespace engine
