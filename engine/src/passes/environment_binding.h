#pragma once
// Descriptor set kEnvironmentSet of the mesh and background pipelines: the
// one cube map a draw reflects (the static environment, or an object's probe).

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

// Layouts made by this call are identically defined, and so compatible.
DescriptorSetLayout createEnvironmentSetLayout(VkDevice device);

class EnvironmentBinding {
public:
    EnvironmentBinding(const Context& context, VkDescriptorSetLayout layout);

    // Only while no submitted frame still reads the set.
    void bind(VkDevice device, VkImageView cube, VkSampler sampler);
    VkDescriptorSet set() const { return set_; }

private:
    DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace engine
