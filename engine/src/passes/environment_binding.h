#pragma once
// Descriptor set kEnvironmentSet of the mesh and background pipelines: the
// one environment a draw reflects (the static environment, or an object's
// probe): its cube map and, with sphere or paraboloid maps, the map made
// from it (passes/environment_atlas.h). A pipeline reads one of the two.

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class EnvironmentAtlas;

// Layouts made by this call are identically defined, and so compatible.
DescriptorSetLayout createEnvironmentSetLayout(VkDevice device);

class EnvironmentBinding {
public:
    EnvironmentBinding(const Context& context, VkDescriptorSetLayout layout);

    // Only while no submitted frame still reads the set. Without an atlas,
    // the atlas binding holds the cube's faces, which no pipeline reads.
    void bind(VkDevice device, const GpuImage& cube, const EnvironmentAtlas* atlas, VkSampler sampler);
    VkDescriptorSet set() const { return set_; }

private:
    DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    ImageView cubeFaces_;  // the cube as a 2D array, where there is no atlas
};

}  // namespace engine
