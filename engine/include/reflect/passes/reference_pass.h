#pragma once
// A minimal forward renderer to read the renderer's speed against, in the
// same run on the same machine (reflect-frame-benchmark): the draw lists the
// renderer's passes would draw (the same vertex and index buffers, instances,
// transforms, culling, face winding and reversed-depth test) drawn with
// deliberately simple shaders into a single-sample target.
//
// - Constant shading: position in, one colour out; what is left is
//   rasterisation, depth testing and framebuffer writes.
// - Naive shading: three texture fetches, the TBN transform, one Blinn-Phong
//   light, a cube-map reflection and Schlick's Fresnel; owners of a probe
//   reflect that probe's reference capture, everything else one cube
//   captured at construction from the centre of the scene.
// - Captures: each probe's six faces, culled per face, drawn with base
//   colour and Lambert into an RGBA16F cube without a mip chain.
//
// No background pass, no multisampling, no tone mapping: the naive frame is
// the captures and then the naive main pass.

#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/scene/camera.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class LiveScene;
class ReferenceCube;
class RenderTarget;

class ReferencePass {
public:
    enum class Shading { Constant, Naive };

    // Makes the pipelines and one cube per probe of `scene` (at its probe
    // size), and captures every cube once; waits for the device. The scene
    // must outlive the pass.
    ReferencePass(const Context& context, const LiveScene& scene);
    ~ReferencePass();  // once the device no longer uses the pass
    ReferencePass(const ReferencePass&) = delete;
    ReferencePass& operator=(const ReferencePass&) = delete;

    // Every probe of the scene, as it is posed now, into its reference cube.
    void recordCaptures(VkCommandBuffer cmd) const;
    // The main pass's draw list for `view` into `target`, which must be
    // single-sample; on return its colour image is in TRANSFER_SRC_OPTIMAL.
    // Writes the pass's uniforms: only once no earlier submission of the
    // pass is still pending.
    void recordMain(VkCommandBuffer cmd, const RenderTarget& target, const View& view, Shading shading);

private:
    struct Pipelines {
        Pipeline opaque;
        Pipeline blend;
    };
    void recordCapture(VkCommandBuffer cmd, const ReferenceCube& cube, const glm::vec3& centre, int owner) const;

    const Context& context_;
    const LiveScene& scene_;
    DescriptorSetLayout viewLayout_;
    DescriptorSetLayout materialLayout_;
    DescriptorSetLayout environmentLayout_;
    PipelineLayout layout_;
    Buffer uniforms_;
    DescriptorPool viewPool_;
    VkDescriptorSet viewSet_ = VK_NULL_HANDLE;
    Pipelines constant_, naive_, capture_;
    GpuSampler cubeSampler_;
    GpuImage captureDepth_;
    std::unique_ptr<ReferenceCube> surroundings_;          // what surfaces without a probe reflect
    std::vector<std::unique_ptr<ReferenceCube>> probes_;  // one per probe of the scene
};

}  // namespace engine
