#pragma once
// Descriptor set 2 of the mesh and background pipelines: the one cube map a
// draw reflects (the static environment, or an object's probe).

#include <vulkan/vulkan.h>

#include "engine/resources.h"

namespace engine {

class Context;

DescriptorSetLayout createEnvironmentSetLayout(VkDevice device);

// A pool holding exactly one set of `layout`, whose one binding has `type`.
DescriptorPool allocateSingleSet(VkDevice device, VkDescriptorType type, VkDescriptorSetLayout layout,
                                 VkDescriptorSet& set);

class EnvironmentBinding {
public:
    EnvironmentBinding() = default;
    EnvironmentBinding(const Context& context, VkDescriptorSetLayout layout);

    // Only while no submitted frame still reads the set.
    void bind(VkDevice device, VkImageView cube, VkSampler sampler);
    VkDescriptorSet set() const { return set_; }

private:
    DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace engine
