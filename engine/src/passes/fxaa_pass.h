#pragma once
// FXAA over a target's whole scene image, into its colour image: the image
// is copied across as it is, fxaa_edges.comp lists the pixels on an edge in
// the target's edge list, and fxaa_filter.comp, dispatched as that list
// says, filters those pixels alone. On lavapipe a fragment pass over every
// pixel costs about 2 ms at 1280x720 before it reads anything, and a pass
// that tested each pixel against an edge mask shaded whole 4 x 4 blocks of
// it; the copy costs 0.4 ms, and the list packs the edge pixels eight to a
// vector.

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class RenderTarget;

class FxaaPass {
public:
    FxaaPass(const Context& context, uint32_t framesInFlight);

    // The scene image must be in SHADER_READ_ONLY_OPTIMAL and is left so; the
    // colour image is left in TRANSFER_SRC_OPTIMAL. `sampler`: bilinear,
    // clamped to the edge (both passes read the border texels so), one
    // level. Rewrites frameSlot's descriptor set: only once the slot's last
    // frame has completed.
    void record(VkCommandBuffer cmd, uint32_t frameSlot, const RenderTarget& target, VkSampler sampler) const;

private:
    VkDevice device_;
    DescriptorSetLayout setLayout_;
    PipelineLayout layout_;
    DescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;  // one per frame slot
    Pipeline edges_;
    Pipeline filter_;
};

}  // namespace engine
