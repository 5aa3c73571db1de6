#pragma once
// The glTF metallic-roughness material as the mesh shaders see it, in one
// place: descriptor set kMaterialSet's layout, the mesh pipelines that read
// it, and a scene's material sets written against it.

#include <array>
#include <functional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/scene/scene.h"
#include "reflect/vulkan/resources.h"
#include "upload/shader_types.h"

namespace engine {

class Context;

// Layouts made by this call are identically defined, and so compatible: the
// sets of any scene bind to the pipelines of any renderer.
DescriptorSetLayout createMaterialSetLayout(VkDevice device);

// What a draw's pipeline is specialised for beyond its pass's
// ShadingVariant: its material's alpha mode, the textures it samples (an
// occlusion read with metallic-roughness is not one), layers and unlitness
// (no layer the material lacks is compiled in, and no texture that neither
// it nor the materials sharing its pipeline have: upload/shared_variants.h),
// and whether the draw reflects a live probe (a probe owner's draw in the
// main pass), whose box it then reads.
struct MaterialVariant {
    int32_t alphaMode = gpu::kAlphaOpaque;  // gpu::kAlpha*
    int32_t textures = 0;                   // bit gpu::kTex* set: that texture is sampled
    int32_t layers = 0;                     // gpu::kLayer* bits
    bool unlit = false;
    bool reflectsProbe = false;
    auto operator<=>(const MaterialVariant&) const = default;
};
// The material's own variant, with reflectsProbe false (MaterialSets shares it).
MaterialVariant materialVariant(const Material& material);

// What a pass's pipelines are specialised for (shaders/include/pipeline_constants.glsl).
struct ShadingVariant {
    int32_t debugView = gpu::kDebugNone;
    int32_t tonemap = gpu::kTonemapNeutral;
    bool deformingVertices = false;  // whether the scene deforms in the vertex shader
    int32_t environmentMap = gpu::kEnvironmentCube;  // kEnvironment*
    auto operator<=>(const ShadingVariant&) const = default;
};

// A material's mesh pipeline. By alpha mode: opaque surfaces never discard,
// so the rasteriser can test depth before shading; masked ones discard below
// their cutoff; blended ones blend "over" without writing depth.
// `deforming`: with the vertex shader that deforms (mesh_deformed.vert).
Pipeline createMeshPipeline(VkDevice device, VkPipelineLayout layout, VkFormat colorFormat, VkFormat depthFormat,
                            VkSampleCountFlagBits samples, const ShadingVariant& variant,
                            const MaterialVariant& material, bool deforming);

// What the mesh shaders read of a material (the ray tracer reads it too).
gpu::MaterialUniforms packMaterial(const Material& material);

// The fragment specialization constants of `variant` and `material`.
std::vector<int32_t> specializationConstants(const ShadingVariant& variant, const MaterialVariant& material);

// A material's textures in slot order (gpu::kTex*), each with whether it
// holds colour (sampled as sRGB) or data (linear).
struct SlotTexture {
    const TextureRef* ref;
    bool srgb;
};
std::array<SlotTexture, gpu::kTextureSlots> slotTextures(const Material& material);

// What lavapipe's shader key holds of a bound texture besides its format
// (upload/shared_variants.h).
struct TextureKey {
    VkSampler sampler = VK_NULL_HANDLE;
    bool powerOfTwoWidth = true;
    bool powerOfTwoHeight = true;
    bool mipmapped = true;
    bool operator==(const TextureKey&) const = default;
    // The stand-ins' shape: 2x2 with two levels.
    bool likeStandIn() const { return powerOfTwoWidth && powerOfTwoHeight && mipmapped; }
};

// What a present texture slot samples.
struct SlotImage {
    VkImageView view;
    TextureKey key;
};

// What an absent texture's slot is bound to: white in the slot's colour
// space, or for a normal map a flat normal (2x2, two levels), with the
// sampler of the other textures its pipeline samples there, or `sampler`.
struct StandIns {
    VkImageView whiteLinear;
    VkImageView whiteSrgb;
    VkImageView flatNormal;
    VkSampler sampler;
};

// One descriptor set per material: its uniforms and its textures, the
// absent ones bound to stand-ins. With `share`, materials share pipelines
// where lavapipe then compiles no more shaders (upload/shared_variants.h).
class MaterialSets {
public:
    using ImageOf = std::function<SlotImage(const TextureRef& texture, bool srgb)>;
    MaterialSets(const Context& context, std::span<const Material* const> materials, const ImageOf& imageOf,
                 bool share, const StandIns& standIns);

    VkDescriptorSet set(size_t material) const { return sets_[material]; }
    const MaterialVariant& variant(size_t material) const { return variantOf_[material]; }
    const std::vector<MaterialVariant>& variants() const { return variants_; }  // sorted, each once

private:
    DescriptorSetLayout layout_;
    Buffer uniforms_;
    DescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;
    std::vector<MaterialVariant> variantOf_;
    std::vector<MaterialVariant> variants_;
};

}  // namespace engine
