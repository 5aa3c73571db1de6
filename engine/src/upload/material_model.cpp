#include "upload/material_model.h"

#include <algorithm>
#include <cstring>

#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/pipeline.h"
#include "upload/shared_variants.h"

#include "spirv/mesh_frag.h"
#include "spirv/mesh_deformed_vert.h"
#include "spirv/mesh_vert.h"

namespace engine {

namespace {

// Bit gpu::kTex* set: the material has that texture.
int32_t presentTextures(const Material& m) {
    int32_t present = 0;
    const auto slots = slotTextures(m);
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot)
        if (slots[slot].ref->present()) present |= 1 << slot;
    return present;
}

}  // namespace

gpu::MaterialUniforms packMaterial(const Material& m) {
    gpu::MaterialUniforms u{};
    u.baseColorFactor = m.baseColorFactor;
    u.emissive = m.emissiveFactor * m.emissiveStrength;
    u.alphaCutoff = m.alphaCutoff;
    u.metallic = m.metallicFactor;
    u.roughness = m.roughnessFactor;
    u.normalScale = m.normalScale;
    u.occlusionStrength = m.occlusionStrength;
    const auto slots = slotTextures(m);
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
        const glm::mat3& t = slots[slot].ref->transform;  // column-major: t[column][row]
        u.uvTransform[2 * slot] = {t[0][0], t[1][0], t[2][0], 0.0f};
        u.uvTransform[2 * slot + 1] = {t[0][1], t[1][1], t[2][1], 0.0f};
    }
    u.doubleSided = m.doubleSided ? 1 : 0;
    u.unlit = m.unlit ? 1 : 0;
    // KHR_materials_ior and KHR_materials_specular: f0 = ((ior - 1) / (ior + 1))^2 * colour (the shader
    // multiplies the colour texture in and clamps to 1).
    const float reflectance = (m.ior - 1.0f) / (m.ior + 1.0f);
    u.dielectricF0 = glm::vec3(reflectance * reflectance) * m.specularColorFactor;
    u.specularWeight = m.specularFactor;
    u.transmission = m.transmissionFactor;
    u.clearcoat = m.clearcoatFactor;
    u.clearcoatRoughness = m.clearcoatRoughnessFactor;
    u.clearcoatNormalScale = m.clearcoatNormalScale;
    u.clearcoatTexCoord = m.clearcoatTexture.texCoord;
    u.clearcoatRoughnessTexCoord = m.clearcoatRoughnessTexture.texCoord;
    u.clearcoatNormalTexCoord = m.clearcoatNormalTexture.texCoord;
    u.specularTexCoord = m.specularTexture.texCoord;
    u.specularColorTexCoord = m.specularColorTexture.texCoord;
    u.transmissionTexCoord = m.transmissionTexture.texCoord;
    u.thickness = m.thicknessFactor;
    u.ior = m.ior;
    u.thicknessTexCoord = m.thicknessTexture.texCoord;
    u.attenuationPerUnit = glm::pow(m.attenuationColor, glm::vec3(1.0f / m.attenuationDistance));
    u.textureMask = presentTextures(m);
    u.baseColorTexCoord = m.baseColorTexture.texCoord;
    u.metallicRoughnessTexCoord = m.metallicRoughnessTexture.texCoord;
    u.normalTexCoord = m.normalTexture.texCoord;
    u.occlusionTexCoord = m.occlusionTexture.texCoord;
    u.emissiveTexCoord = m.emissiveTexture.texCoord;
    return u;
}

DescriptorSetLayout createMaterialSetLayout(VkDevice device) {
    std::array<VkDescriptorSetLayoutBinding, 1 + gpu::kTextureSlots> bindings{};
    bindings[0] = {gpu::kMaterialUniformBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                   nullptr};
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot)
        bindings[1 + slot] = {gpu::kMaterialTextureBinding + slot, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                              VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    return createDescriptorSetLayout(device, bindings);
}

MaterialVariant materialVariant(const Material& m) {
    MaterialVariant v;
    v.alphaMode = m.alphaMode == AlphaMode::Blend  ? gpu::kAlphaBlend
                  : m.alphaMode == AlphaMode::Mask ? gpu::kAlphaMask
                                                   : gpu::kAlphaOpaque;
    v.textures = presentTextures(m);
    if (m.clearcoatFactor > 0.0f) v.layers |= gpu::kLayerClearcoat;
    if (m.transmissionFactor > 0.0f) v.layers |= gpu::kLayerTransmission;
    if (m.specularTexture.present() || m.specularColorTexture.present()) v.layers |= gpu::kLayerSpecularTextures;
    if (m.occlusionInMetallicRoughness && m.metallicRoughnessTexture.present()) {
        v.layers |= gpu::kLayerOcclusionInMetallicRoughness;
        v.textures &= ~(1 << gpu::kTexOcclusion);  // read with the metallic-roughness texel
    }
    // Textures of a layer the material lacks are never read.
    if (!(v.layers & gpu::kLayerClearcoat))
        v.textures &= ~(1 << gpu::kTexClearcoat | 1 << gpu::kTexClearcoatRoughness | 1 << gpu::kTexClearcoatNormal);
    if (!(v.layers & gpu::kLayerTransmission)) v.textures &= ~(1 << gpu::kTexTransmission | 1 << gpu::kTexThickness);
    v.unlit = m.unlit;
    return v;
}

std::vector<int32_t> specializationConstants(const ShadingVariant& variant, const MaterialVariant& material) {
    static_assert(gpu::kSpecAlphaMode == 0 && gpu::kSpecDebugView == 1 && gpu::kSpecTonemap == 2 &&
                  gpu::kSpecLayers == 3 && gpu::kSpecEnvironmentMap == 4 && gpu::kSpecTextures == 5 &&
                  gpu::kSpecUnlit == 6 && gpu::kSpecReflectsProbe == 7);
    return {material.alphaMode,     variant.debugView, variant.tonemap,        material.layers,
            variant.environmentMap, material.textures, material.unlit ? 1 : 0, material.reflectsProbe ? 1 : 0};
}

Pipeline createMeshPipeline(VkDevice device, VkPipelineLayout layout, VkFormat colorFormat, VkFormat depthFormat,
                            VkSampleCountFlagBits samples, const ShadingVariant& variant,
                            const MaterialVariant& material, bool deforming) {
    ShaderModule vertexShader =
        createShaderModule(device, deforming ? shaderCode(spirv_mesh_deformed_vert) : shaderCode(spirv_mesh_vert));
    ShaderModule fragmentShader = createShaderModule(device, shaderCode(spirv_mesh_frag));
    GraphicsPipelineDesc mesh;
    mesh.layout = layout;
    mesh.vertexShader = vertexShader.get();
    mesh.fragmentShader = fragmentShader.get();
    mesh.vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    mesh.vertexAttributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv0)},
        {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv1)},
        {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)},
    };
    mesh.colorFormat = colorFormat;
    mesh.depthFormat = depthFormat;
    mesh.samples = samples;
    mesh.fragmentConstants = specializationConstants(variant, material);
    if (material.alphaMode == gpu::kAlphaBlend) {
        mesh.depthWrite = false;
        mesh.alphaBlend = true;
    }
    return createGraphicsPipeline(device, mesh);
}

std::array<SlotTexture, gpu::kTextureSlots> slotTextures(const Material& m) {
    return {{{&m.baseColorTexture, true},
             {&m.metallicRoughnessTexture, false},
             {&m.normalTexture, false},
             {&m.occlusionTexture, false},
             {&m.emissiveTexture, true},
             {&m.clearcoatTexture, false},
             {&m.clearcoatRoughnessTexture, false},
             {&m.clearcoatNormalTexture, false},
             {&m.thicknessTexture, false},
             {&m.specularTexture, false},
             {&m.specularColorTexture, true},
             {&m.transmissionTexture, false}}};
}

MaterialSets::MaterialSets(const Context& context, std::span<const Material* const> materials, const ImageOf& imageOf,
                           bool share, const StandIns& standIns)
    : layout_(createMaterialSetLayout(context.device())) {
    VkDevice device = context.device();
    std::vector<std::array<SlotTexture, gpu::kTextureSlots>> slots;
    std::vector<MaterialTextures> textures;
    for (const Material* m : materials) {
        slots.push_back(slotTextures(*m));
        MaterialTextures t{materialVariant(*m), {}};
        for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
            const SlotTexture& texture = slots.back()[slot];
            if (t.variant.textures & (1 << slot))
                t.sampled[slot] = imageOf(*texture.ref, texture.srgb).key;
            else if (texture.ref->present())
                t.unsampled |= 1 << slot;
        }
        textures.push_back(t);
    }
    std::vector<SharedVariant> shared;
    if (share)
        shared = shareVariants(textures);
    else
        for (const MaterialTextures& t : textures) shared.push_back({t.variant, {}});

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    const VkDeviceSize stride = (sizeof(gpu::MaterialUniforms) + alignment - 1) / alignment * alignment;
    uniforms_ = Buffer(context, stride * materials.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    for (size_t i = 0; i < materials.size(); ++i) {
        gpu::MaterialUniforms u = packMaterial(*materials[i]);
        // The flat stand-in's texel is flat only to within a byte's step; at
        // normal scale 0 it is flat exactly.
        if (shared[i].standsIn(gpu::kTexNormal)) u.normalScale = 0.0f;
        if (shared[i].standsIn(gpu::kTexClearcoatNormal)) u.clearcoatNormalScale = 0.0f;
        std::memcpy(static_cast<uint8_t*>(uniforms_.mapped()) + i * stride, &u, sizeof(u));
        variantOf_.push_back(shared[i].variant);
    }
    variants_ = variantOf_;
    std::sort(variants_.begin(), variants_.end());
    variants_.erase(std::unique(variants_.begin(), variants_.end()), variants_.end());

    const uint32_t count = uint32_t(materials.size());
    const std::array<VkDescriptorPoolSize, 2> sizes = {
        {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, count},
         {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count * gpu::kTextureSlots}}};
    pool_ = createDescriptorPool(device, count, sizes);
    const std::vector<VkDescriptorSetLayout> layouts(count, layout_.get());
    sets_ = allocateDescriptorSets(device, pool_.get(), layouts);

    for (uint32_t i = 0; i < count; ++i) {
        VkDescriptorBufferInfo bufferInfo{uniforms_.handle(), i * stride, sizeof(gpu::MaterialUniforms)};
        std::array<VkDescriptorImageInfo, gpu::kTextureSlots> imageInfos;
        for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
            const SlotTexture& texture = slots[i][slot];
            if (texture.ref->present()) {
                const SlotImage image = imageOf(*texture.ref, texture.srgb);
                imageInfos[slot] = {image.key.sampler, image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                continue;
            }
            const bool normal = slot == uint32_t(gpu::kTexNormal) || slot == uint32_t(gpu::kTexClearcoatNormal);
            const VkImageView view = normal         ? standIns.flatNormal
                                     : texture.srgb ? standIns.whiteSrgb
                                                    : standIns.whiteLinear;
            const VkSampler sampler = shared[i].standsIn(slot) ? shared[i].standInSamplers[slot] : standIns.sampler;
            imageInfos[slot] = {sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        }
        std::array<VkWriteDescriptorSet, 2> writes{};
        writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[0].dstSet = sets_[i];
        writes[0].dstBinding = gpu::kMaterialUniformBinding;
        writes[0].descriptorCount = 1;
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[0].pBufferInfo = &bufferInfo;
        writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[1].dstSet = sets_[i];
        writes[1].dstBinding = gpu::kMaterialTextureBinding;
        writes[1].descriptorCount = gpu::kTextureSlots;  // the slots' bindings are consecutive: one write fills them
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[1].pImageInfo = imageInfos.data();
        vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
}

}  // namespace engine
