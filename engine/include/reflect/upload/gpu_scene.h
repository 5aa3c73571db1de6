#pragma once
// A Scene's data on the GPU: one vertex and one index buffer, its textures
// with full mip chains, samplers, and a descriptor set per material (as the
// material model, upload/material_model.h, lays them out). It owns the Scene;
// the decoded pixels of its images and its deformation inputs are released
// once uploaded (their sizes stay), and its materials read occlusion packed
// with metallic-roughness where they can (packOcclusion: new images and
// textures, and the textures they name changed).
//
// Skinned and morphed mesh instances are posed from the skin influences and
// morph deltas uploaded here, in one of two places (DeformationStage): by
// default the deformation pass writes posed copies of their vertices each
// frame into the vertex buffer after the scene's own vertices, and every
// pass draws those; or the vertex shader of each draw poses what it draws.

#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/scene/scene.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class MaterialSets;
struct MaterialVariant;

// Where skinned and morphed vertices are posed. On lavapipe, with probes, a
// compute pass that poses each vertex once per frame costs less than
// posing it again in each of a frame's passes (reflect-frame-benchmark
// --deformation measures both).
enum class DeformationStage { ComputePass, VertexShader };

struct GpuSceneOptions {
    float maxAnisotropy = 1.0f;  // 1: trilinear only
    DeformationStage deformation = DeformationStage::ComputePass;
    // Uploads go through two staging buffers of this size (at least one row
    // of the widest texture) that take turns, whatever the scene's size.
    // On lavapipe staging memory is resident memory; two slots of 2 MiB
    // upload as fast as two of 8 MiB.
    VkDeviceSize stagingSlotBytes = VkDeviceSize(2) << 20;
    // Materials share mesh pipelines where lavapipe then compiles no more
    // shaders, sampling stand-ins for the textures they lack
    // (upload/shared_variants.h): fewer pipelines to compile (150-250 ms each
    // on a fresh machine), and a main pass some 7% slower in the default
    // scene. The better choice for a single frame.
    bool sharedPipelines = false;
};

class GpuScene {
public:
    GpuScene(const Context& context, Scene scene, const GpuSceneOptions& options = {});
    ~GpuScene();
    GpuScene(GpuScene&&) noexcept;

    VkBuffer vertexBuffer() const { return vertices_.handle(); }
    VkBuffer indexBuffer() const { return indices_.handle(); }

    // A primitive of a deformed instance and where its posed vertices go
    // (its own vertices when the vertex shader deforms).
    struct DeformedPrimitive {
        uint32_t instance;   // into Scene::meshInstances
        uint32_t primitive;  // into that instance's mesh's primitives
        uint32_t posedFirstVertex;
    };
    const std::vector<DeformedPrimitive>& deformedPrimitives() const { return deformed_; }
    // The index among deformedPrimitives() of `primitive` (of the instance's
    // mesh); -1 for a rigid instance.
    int deformedIndex(uint32_t instance, const Primitive* primitive) const;
    // Whether some draw poses its vertices in the vertex shader.
    bool deformsInVertexShader() const { return deformation_ == DeformationStage::VertexShader && !deformed_.empty(); }
    VkBuffer influenceBuffer() const { return influences_.handle(); }
    VkBuffer morphDeltaBuffer() const { return morphDeltas_.handle(); }
    // The vertexOffset of a draw of `primitive` (of the instance's mesh): 0,
    // or, for an instance the deformation pass poses, the distance to its
    // posed vertices.
    int32_t vertexOffset(uint32_t instance, const Primitive* primitive) const;
    // material -1 is the glTF default material.
    VkDescriptorSet materialSet(int material) const;
    // What the pipelines drawing `material` are specialised for, and the scene's variants, each once.
    const MaterialVariant& materialVariant(int material) const;
    const std::vector<MaterialVariant>& materialVariants() const;

    const Scene& scene() const { return scene_; }
    // For posing (animateScene) between frames: transforms may change, the
    // meshes, materials and textures on the GPU may not.
    Scene& scene() { return scene_; }

    // The staging memory the upload held, both buffers together.
    VkDeviceSize stagingBytes() const { return stagingBytes_; }

private:
    struct ImageKey {
        int image;
        bool srgb;
        bool operator==(const ImageKey&) const = default;
    };
    void placePosedVertices(const Context& context);
    void uploadBuffersAndImages(const Context& context, VkDeviceSize stagingSlotBytes);
    void createSamplers(const Context& context, const GpuSceneOptions& options);
    void createMaterials(const Context& context, bool sharedPipelines);
    int gpuImageFor(int image, bool srgb) const;
    size_t materialSlot(int material) const;  // in materialSets_

    Scene scene_;
    Buffer vertices_;  // the scene's vertices, then the posed ones
    Buffer indices_;
    Buffer influences_;
    Buffer morphDeltas_;
    DeformationStage deformation_;
    uint32_t posedVertices_ = 0;
    std::vector<DeformedPrimitive> deformed_;
    std::vector<int> firstDeformed_;  // per instance: its first primitive's index in deformed_, or -1
    std::vector<ImageKey> imageKeys_;   // what each of images_ holds
    std::vector<GpuImage> images_;      // then the absent textures' stand-ins: white linear, white sRGB, a flat normal
    std::vector<GpuSampler> samplers_;  // each distinct sampler once
    std::vector<size_t> samplerOf_;     // into samplers_: each scene sampler's, then the glTF default's
    std::unique_ptr<MaterialSets> materialSets_;  // scene materials, then the default material
    VkDeviceSize stagingBytes_ = 0;
};

}  // namespace engine
