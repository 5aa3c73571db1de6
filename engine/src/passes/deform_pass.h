#pragma once
// The deformation pass: before anything draws, a compute dispatch per
// primitive of each skinned or morphed instance writes its posed vertices
// (morph targets, then the skin, as glTF orders them) from the joint
// matrices and morph weights that updatePose left in its MeshInstance. Every
// pass of the frame then draws the same posed vertices, so the probes' six
// faces and the main pass pose each vertex once between them. An instance
// whose pose has not changed since it was last posed is not posed again.
//
// Where the scene deforms in the vertex shader (DeformationStage), the pass
// dispatches nothing: it writes the slot's joints and weights, and keeps
// set kDeformSet, which every deforming draw binds, with a DeformConstants
// per deformed primitive and slot that the draw reads at its first instance.

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "deform_interface.h"
#include "reflect/upload/gpu_scene.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

// The layout of set kDeformSet; identically defined each call, and so compatible.
DescriptorSetLayout createDeformDrawSetLayout(VkDevice device);

class DeformPass {
public:
    // For a scene with deformed primitives; frameSlots as the renderer's.
    DeformPass(const Context& context, const GpuScene& scene, uint32_t frameSlots);
    ~DeformPass();

    // Writes the slot's joint matrices and weights (no submitted frame may
    // still read the slot) and records the dispatches, between barriers
    // against the draws before and after. Returns the primitives posed (each
    // deformed primitive where its draws pose it).
    uint32_t record(VkCommandBuffer cmd, uint32_t slot, const GpuScene& scene);

    // For draws that deform: their set kDeformSet, and the firstInstance that
    // selects deformed primitive `index` (GpuScene::deformedIndex) in `slot`.
    VkDescriptorSet drawSet() const { return drawSet_; }
    uint32_t drawInstance(uint32_t slot, int index) const { return slot * drawsPerSlot_ + uint32_t(index); }

private:
    // Where an instance's joints and weights begin in a slot.
    struct InstanceData {
        uint32_t firstJoint = 0;   // in mat4s: two per joint
        uint32_t firstWeight = 0;  // in floats
        uint64_t posedKey = 0;     // of the pose last recorded; 0: never posed
    };

    void createComputePass(const Context& context, const GpuScene& scene);
    void createDrawSet(const Context& context, const GpuScene& scene, uint32_t frameSlots);
    // The constants that deform primitive `d` in `slot`, but for its run.
    gpu::DeformConstants constants(const GpuScene& scene, const GpuScene::DeformedPrimitive& d, uint32_t slot) const;
    // Writes what `slot` holds of the joints and weights of instance `i`.
    void writePose(uint32_t slot, size_t i, const MeshInstance& instance);

    uint32_t jointsPerSlot_ = 0, weightsPerSlot_ = 0;  // mat4s and floats
    uint32_t drawsPerSlot_ = 0;                        // DeformConstants: one per deformed primitive
    std::vector<InstanceData> instances_;              // per mesh instance
    Buffer joints_;
    Buffer weights_;
    // The compute pass:
    DescriptorSetLayout setLayout_;
    PipelineLayout layout_;
    Pipeline pipeline_;
    DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    // Deforming draws:
    DescriptorSetLayout drawSetLayout_;
    Buffer draws_;
    DescriptorPool drawPool_;
    VkDescriptorSet drawSet_ = VK_NULL_HANDLE;
};

}  // namespace engine
