#include "passes/pass_uniforms.h"

#include <cstring>

#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"

namespace engine {

DescriptorSetLayout createFrameSetLayout(VkDevice device) {
    const VkDescriptorSetLayoutBinding binding{gpu::kFrameBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
                                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    return createDescriptorSetLayout(device, {&binding, 1});
}

PassUniforms::PassUniforms(const Context& context, uint32_t frameSlots, uint32_t probes)
    : passesPerSlot_(probeFacePass(probes, 0)), layout_(createFrameSetLayout(context.device())) {
    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    stride_ = (sizeof(gpu::FrameUniforms) + alignment - 1) / alignment * alignment;
    buffer_ = Buffer(context, stride_ * passesPerSlot_ * frameSlots, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);

    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1};
    pool_ = createDescriptorPool(context.device(), 1, {&size, 1});
    const VkDescriptorSetLayout layout = layout_.get();
    set_ = allocateDescriptorSets(context.device(), pool_.get(), {&layout, 1})[0];
    VkDescriptorBufferInfo bufferInfo{buffer_.handle(), 0, sizeof(gpu::FrameUniforms)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = gpu::kFrameBinding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
}

void PassUniforms::write(uint32_t slot, uint32_t pass, const gpu::FrameUniforms& uniforms) {
    std::memcpy(static_cast<uint8_t*>(buffer_.mapped()) + offset(slot, pass), &uniforms, sizeof(uniforms));
}

void PassUniforms::bind(VkCommandBuffer cmd, VkPipelineLayout layout, uint32_t slot, uint32_t pass) const {
    const uint32_t dynamicOffset = uint32_t(offset(slot, pass));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, gpu::kFrameSet, 1, &set_, 1, &dynamicOffset);
}

}  // namespace engine
