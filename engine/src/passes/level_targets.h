#pragma once
// What the compute passes that write an image level by level from a cube map
// share (the probes' GGX prefilter, sphere and paraboloid maps): a
// descriptor set per level, with the cube sampled at kLevelSourceBinding and
// that level of the target, as a storage 2D array of all its layers, at
// kLevelTargetBinding.

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

// Identically defined each call, and so compatible.
DescriptorSetLayout createLevelPassSetLayout(VkDevice device);

class LevelTargets {
public:
    LevelTargets() = default;
    // Levels `first` to `last` of `target`, each written from `source`
    // (sampled with `sampler`); both must outlive it.
    LevelTargets(VkDevice device, const GpuImage& source, VkSampler sampler, const GpuImage& target, uint32_t first,
                 uint32_t last);

    uint32_t count() const { return uint32_t(sets_.size()); }
    VkDescriptorSet set(uint32_t level) const { return sets_[level - first_]; }

private:
    DescriptorSetLayout layout_;
    DescriptorPool pool_;
    std::vector<ImageView> views_;
    std::vector<VkDescriptorSet> sets_;
    uint32_t first_ = 0;
};

}  // namespace engine
