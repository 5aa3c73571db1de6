#pragma once
// Which materials share a mesh pipeline. lavapipe compiles each pipeline's
// fragment shader at its first draw (150-250 ms each with a cold cache, a
// tenth of that warm), and again for each combination of bound textures
// that differs in its shader key: a texture's sampler and shape (sides a
// power of two or not, levels below the first or not), beyond the slot's
// format. So materials of one alpha mode, layers and unlitness whose
// textures agree in that key, slot by slot, share one pipeline, which
// samples every texture any of them has. Where a material lacks one, a
// stand-in that changes nothing is sampled instead (white, or a flat normal,
// of the stand-ins' shape) with the sampler its pipeline's other materials
// use there, so that the key stays the same.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "upload/material_model.h"

namespace engine {

struct MaterialTextures {
    MaterialVariant variant;  // the material's own (materialVariant)
    // The key of each texture the variant samples; empty for the others.
    std::array<std::optional<TextureKey>, gpu::kTextureSlots> sampled;
    // Bit gpu::kTex* set: a texture the material has but does not sample
    // (an occlusion packed into metallic-roughness), which is bound as it
    // is and so cannot be replaced by a stand-in.
    int32_t unsampled = 0;
};

struct SharedVariant {
    MaterialVariant variant;  // samples every texture that its sharers do
    // For each slot the shared variant samples and the material lacks, the
    // sampler its stand-in takes; null elsewhere.
    std::array<VkSampler, gpu::kTextureSlots> standInSamplers{};
    bool standsIn(uint32_t slot) const { return standInSamplers[slot] != VK_NULL_HANDLE; }
};

// One entry per material, in order. Materials join the first earlier group
// they agree with, so the result does not depend on anything but the order.
std::vector<SharedVariant> shareVariants(std::span<const MaterialTextures> materials);

}  // namespace engine
