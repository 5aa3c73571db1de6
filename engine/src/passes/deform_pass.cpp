#include "passes/deform_pass.h"

#include <array>
#include <cstring>
#include <span>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "base/content_hash.h"
#include "deform_interface.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "spirv/deform_comp.h"

namespace engine {
namespace {

// Vulkan guarantees 65535 workgroups a dispatch.
constexpr uint32_t kMaxRunVertices = 65535u * DEFORM_GROUP_SIZE;

uint64_t poseKey(const MeshInstance& instance) {
    ContentHash hash;
    for (const glm::mat4& m : instance.jointMatrices) hash.add(m);
    for (float w : instance.morphWeights) hash.add(w);
    const uint64_t key = hash.value();
    return key == 0 ? 1 : key;  // 0 means "never posed"
}

// The matrix that carries normals with a joint. A singular joint (scaled to
// nothing) has none: its matrix flattens them, and where a normal vanishes
// the vertex shader takes +Z.
glm::mat4 normalMatrix(const glm::mat4& joint) {
    const glm::mat3 m(joint);
    if (std::abs(glm::determinant(m)) < 1e-30f) return glm::mat4(m);
    return glm::mat4(glm::inverseTranspose(m));
}

// Binds each buffer, whole, to its binding of `set` as a storage buffer.
void writeStorageBuffers(VkDevice device, VkDescriptorSet set, std::span<const std::pair<uint32_t, VkBuffer>> buffers) {
    std::vector<VkDescriptorBufferInfo> infos(buffers.size());
    std::vector<VkWriteDescriptorSet> writes(buffers.size());
    for (size_t b = 0; b < buffers.size(); ++b) {
        infos[b] = {buffers[b].second, 0, VK_WHOLE_SIZE};
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = set;
        writes[b].dstBinding = buffers[b].first;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[b].pBufferInfo = &infos[b];
    }
    vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

// The inputs both ways of deforming read, by binding.
std::array<std::pair<uint32_t, VkBuffer>, 4> deformInputs(const GpuScene& scene, VkBuffer joints, VkBuffer weights) {
    return {{{gpu::kDeformInfluenceBinding, scene.influenceBuffer()},
             {gpu::kDeformMorphBinding, scene.morphDeltaBuffer()},
             {gpu::kDeformJointBinding, joints},
             {gpu::kDeformWeightBinding, weights}}};
}

}  // namespace

DescriptorSetLayout createDeformDrawSetLayout(VkDevice device) {
    std::array<VkDescriptorSetLayoutBinding, 5> bindings{};
    const std::array<uint32_t, 5> numbers = {gpu::kDeformInfluenceBinding, gpu::kDeformMorphBinding,
                                             gpu::kDeformJointBinding, gpu::kDeformWeightBinding,
                                             gpu::kDeformDrawBinding};
    for (size_t b = 0; b < bindings.size(); ++b)
        bindings[b] = {numbers[b], VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr};
    return createDescriptorSetLayout(device, bindings);
}

DeformPass::DeformPass(const Context& context, const GpuScene& gpuScene, uint32_t frameSlots) {
    const Scene& scene = gpuScene.scene();
    instances_.resize(scene.meshInstances.size());
    for (size_t i = 0; i < scene.meshInstances.size(); ++i) {
        const MeshInstance& instance = scene.meshInstances[i];
        if (!instance.deformed()) continue;
        instances_[i].firstJoint = jointsPerSlot_;
        instances_[i].firstWeight = weightsPerSlot_;
        jointsPerSlot_ += 2 * uint32_t(instance.jointMatrices.size());
        weightsPerSlot_ += uint32_t(instance.morphWeights.size());
    }
    // Never empty, so that every binding has a buffer.
    joints_ = Buffer(context, std::max<VkDeviceSize>(VkDeviceSize(jointsPerSlot_) * frameSlots, 1) * sizeof(glm::mat4),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    weights_ = Buffer(context, std::max<VkDeviceSize>(VkDeviceSize(weightsPerSlot_) * frameSlots, 1) * sizeof(float),
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    if (gpuScene.deformsInVertexShader())
        createDrawSet(context, gpuScene, frameSlots);
    else
        createComputePass(context, gpuScene);
}

DeformPass::~DeformPass() = default;

void DeformPass::createComputePass(const Context& context, const GpuScene& gpuScene) {
    std::array<VkDescriptorSetLayoutBinding, 5> bindings{};
    for (uint32_t b = 0; b < bindings.size(); ++b)
        bindings[b] = {b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    static_assert(gpu::kDeformVertexBinding == 0 && gpu::kDeformInfluenceBinding == 1 &&
                  gpu::kDeformMorphBinding == 2 && gpu::kDeformJointBinding == 3 && gpu::kDeformWeightBinding == 4);
    const VkDevice device = context.device();
    setLayout_ = createDescriptorSetLayout(device, bindings);
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::DeformConstants)};
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    layout_ = createPipelineLayout(device, {&setLayout, 1}, {&push, 1});
    ShaderModule shader = createShaderModule(device, shaderCode(spirv_deform_comp));
    pipeline_ = createComputePipeline(device, layout_.get(), shader.get());

    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uint32_t(bindings.size())};
    pool_ = createDescriptorPool(device, 1, {&size, 1});
    set_ = allocateDescriptorSets(device, pool_.get(), {&setLayout, 1})[0];
    const auto inputs = deformInputs(gpuScene, joints_.handle(), weights_.handle());
    writeStorageBuffers(device, set_, inputs);
    const std::pair<uint32_t, VkBuffer> vertices{gpu::kDeformVertexBinding, gpuScene.vertexBuffer()};
    writeStorageBuffers(device, set_, {&vertices, 1});
}

void DeformPass::createDrawSet(const Context& context, const GpuScene& gpuScene, uint32_t frameSlots) {
    const VkDevice device = context.device();
    drawSetLayout_ = createDeformDrawSetLayout(device);
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 5};
    drawPool_ = createDescriptorPool(device, 1, {&size, 1});
    const VkDescriptorSetLayout setLayout = drawSetLayout_.get();
    drawSet_ = allocateDescriptorSets(device, drawPool_.get(), {&setLayout, 1})[0];

    // What each slot's draws read never changes: only the joints and weights they point at do.
    const std::vector<GpuScene::DeformedPrimitive>& deformed = gpuScene.deformedPrimitives();
    drawsPerSlot_ = uint32_t(deformed.size());
    draws_ = Buffer(context, VkDeviceSize(drawsPerSlot_) * frameSlots * sizeof(gpu::DeformConstants),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    auto* draws = static_cast<gpu::DeformConstants*>(draws_.mapped());
    for (uint32_t slot = 0; slot < frameSlots; ++slot)
        for (size_t d = 0; d < deformed.size(); ++d)
            draws[drawInstance(slot, int(d))] = constants(gpuScene, deformed[d], slot);
    const auto inputs = deformInputs(gpuScene, joints_.handle(), weights_.handle());
    writeStorageBuffers(device, drawSet_, inputs);
    const std::pair<uint32_t, VkBuffer> drawConstants{gpu::kDeformDrawBinding, draws_.handle()};
    writeStorageBuffers(device, drawSet_, {&drawConstants, 1});
}

gpu::DeformConstants DeformPass::constants(const GpuScene& gpuScene, const GpuScene::DeformedPrimitive& d,
                                           uint32_t slot) const {
    const Scene& scene = gpuScene.scene();
    const MeshInstance& instance = scene.meshInstances[d.instance];
    const Primitive& primitive = scene.meshes[size_t(instance.mesh)].primitives[d.primitive];
    gpu::DeformConstants c{};
    c.sourceVertex = primitive.firstVertex;
    c.posedVertex = d.posedFirstVertex;
    c.vertexCount = primitive.vertexCount;
    c.firstInfluence = primitive.skinnable() ? uint32_t(primitive.firstInfluence) : 0;
    c.firstMorphDelta = uint32_t(primitive.firstMorphDelta);
    c.morphStride = primitive.vertexCount;
    c.morphTargets = std::min<uint32_t>(primitive.morphTargets, uint32_t(instance.morphWeights.size()));
    c.firstWeight = slot * weightsPerSlot_ + instances_[d.instance].firstWeight;
    c.firstJoint = instance.jointMatrices.empty() || !primitive.skinnable()
                       ? gpu::kDeformNone
                       : slot * jointsPerSlot_ + instances_[d.instance].firstJoint;
    return c;
}

void DeformPass::writePose(uint32_t slot, size_t i, const MeshInstance& instance) {
    auto* joints = static_cast<glm::mat4*>(joints_.mapped()) + size_t(slot) * jointsPerSlot_ + instances_[i].firstJoint;
    auto* weights = static_cast<float*>(weights_.mapped()) + size_t(slot) * weightsPerSlot_ + instances_[i].firstWeight;
    for (size_t j = 0; j < instance.jointMatrices.size(); ++j) {
        joints[2 * j] = instance.jointMatrices[j];
        joints[2 * j + 1] = normalMatrix(instance.jointMatrices[j]);
    }
    std::copy(instance.morphWeights.begin(), instance.morphWeights.end(), weights);
}

uint32_t DeformPass::record(VkCommandBuffer cmd, uint32_t slot, const GpuScene& gpuScene) {
    const Scene& scene = gpuScene.scene();
    if (drawSet_ != VK_NULL_HANDLE) {
        // Each slot holds its own pose, read by that slot's draws.
        for (size_t i = 0; i < instances_.size(); ++i)
            if (scene.meshInstances[i].deformed()) writePose(slot, i, scene.meshInstances[i]);
        return drawsPerSlot_;
    }

    std::vector<bool> changed(instances_.size(), false);
    bool any = false;
    for (size_t i = 0; i < instances_.size(); ++i) {
        const MeshInstance& instance = scene.meshInstances[i];
        if (!instance.deformed()) continue;
        const uint64_t key = poseKey(instance);
        if (key == instances_[i].posedKey) continue;
        changed[i] = any = true;
        writePose(slot, i, instance);
        instances_[i].posedKey = key;
    }
    if (!any) return 0;

    // The posed vertices may still be read by earlier frames' draws.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0, nullptr);
    uint32_t posed = 0;
    for (const GpuScene::DeformedPrimitive& d : gpuScene.deformedPrimitives()) {
        if (!changed[d.instance]) continue;
        const gpu::DeformConstants whole = constants(gpuScene, d, slot);
        if (whole.vertexCount == 0) continue;
        for (uint32_t run = 0; run < whole.vertexCount; run += kMaxRunVertices) {
            gpu::DeformConstants c = whole;
            c.sourceVertex += run;
            c.posedVertex += run;
            c.vertexCount = std::min(kMaxRunVertices, whole.vertexCount - run);
            c.firstInfluence += run;  // unread where the primitive has no skin
            c.firstMorphDelta += run;
            vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(c), &c);
            vkCmdDispatch(cmd, (c.vertexCount + DEFORM_GROUP_SIZE - 1) / DEFORM_GROUP_SIZE, 1, 1);
        }
        ++posed;
    }
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
    return posed;
}

}  // namespace engine
