#include "engine/gpu_scene.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "engine/commands.h"
#include "engine/context.h"
#include "engine/mip_chain.h"
#include "gpu/gpu_types.h"
#include "engine/vk_check.h"

namespace engine {
namespace {

VkFilter toVk(Filter f) { return f == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode toVk(Wrap w) {
    switch (w) {
        case Wrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case Wrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

GpuSampler createSampler(const Context& context, const engine::Sampler& s, float maxAnisotropy) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = toVk(s.magFilter);
    info.minFilter = toVk(s.minFilter);
    info.mipmapMode = s.mipmapMode == MipmapMode::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = toVk(s.wrapS);
    info.addressModeV = toVk(s.wrapT);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    // Without mipmapping, glTF samples level 0 only. A maxLod of 0.25 (not 0)
    // keeps minification, and with it minFilter, distinct from magnification.
    info.maxLod = s.mipmapMode == MipmapMode::None ? 0.25f : VK_LOD_CLAMP_NONE;
    bool anisotropic = maxAnisotropy > 1.0f && context.anisotropySupported() && s.mipmapMode != MipmapMode::None;
    info.anisotropyEnable = anisotropic;
    info.maxAnisotropy = anisotropic ? std::min(maxAnisotropy, context.properties().limits.maxSamplerAnisotropy) : 1.0f;
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    return GpuSampler(context.device(), sampler);
}

// A material's textures in shader slot order (gpu::TextureSlot), each with
// whether it holds colour (sRGB) or data (linear).
struct SlotTexture {
    const TextureRef* ref;
    bool srgb;
};
std::array<SlotTexture, gpu::kTextureSlots> slotTextures(const Material& m) {
    return {{{&m.baseColorTexture, true},
             {&m.metallicRoughnessTexture, false},
             {&m.normalTexture, false},
             {&m.occlusionTexture, false},
             {&m.emissiveTexture, true}}};
}

gpu::MaterialUniforms packMaterial(const Material& m) {
    gpu::MaterialUniforms u{};
    u.baseColorFactor = m.baseColorFactor;
    u.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, m.alphaCutoff);
    u.factors = {m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength};
    const auto slots = slotTextures(m);
    int mask = 0;
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
        if (slots[slot].ref->present()) mask |= 1 << slot;
        const glm::mat3& t = slots[slot].ref->transform;  // column-major: t[column][row]
        u.uvTransform[2 * slot] = {t[0][0], t[1][0], t[2][0], 0.0f};
        u.uvTransform[2 * slot + 1] = {t[0][1], t[1][1], t[2][1], 0.0f};
    }
    u.modes = {int(m.alphaMode), m.doubleSided ? 1 : 0, mask, 0};
    u.texCoords = {m.baseColorTexture.texCoord, m.metallicRoughnessTexture.texCoord, m.normalTexture.texCoord,
                   m.occlusionTexture.texCoord};
    u.texCoords2 = {m.emissiveTexture.texCoord, 0, 0, 0};
    return u;
}

}  // namespace

GpuScene::GpuScene(const Context& context, Scene scene, VkDescriptorSetLayout materialLayout,
                   const GpuSceneOptions& options)
    : scene_(std::move(scene)) {
    // Which decoded images are needed, and in which colour space.
    auto want = [&](const TextureRef& ref, bool srgb) {
        if (!ref.present()) return;
        ImageKey key{scene_.textures[ref.texture].image, srgb};
        if (std::find(imageKeys_.begin(), imageKeys_.end(), key) == imageKeys_.end()) imageKeys_.push_back(key);
    };
    for (const Material& m : scene_.materials) {
        for (const SlotTexture& slot : slotTextures(m)) want(*slot.ref, slot.srgb);
    }
    // Images no material samples (height maps, once turned into normal maps)
    // are not needed at all.
    for (size_t i = 0; i < scene_.images.size(); ++i)
        if (std::none_of(imageKeys_.begin(), imageKeys_.end(), [&](const ImageKey& k) { return k.image == int(i); }))
            std::vector<uint8_t>().swap(scene_.images[i].rgba8);
    uploadBuffersAndImages(context);
    createSamplers(context, options);
    createMaterials(context, materialLayout);
}

int GpuScene::gpuImageFor(int image, bool srgb) const {
    auto it = std::find(imageKeys_.begin(), imageKeys_.end(), ImageKey{image, srgb});
    return int(it - imageKeys_.begin());
}

void GpuScene::uploadBuffersAndImages(const Context& context) {
    const VkDeviceSize vertexBytes = scene_.vertices.size() * sizeof(Vertex);
    const VkDeviceSize indexBytes = scene_.indices.size() * sizeof(uint32_t);
    vertices_ = Buffer(context, std::max<VkDeviceSize>(vertexBytes, 4),
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    indices_ = Buffer(context, std::max<VkDeviceSize>(indexBytes, 4),
                      VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);

    // The images to upload: each scene image in each colour space it is used
    // in, then a white texel that stands in for absent textures.
    static const engine::Image white{"white", 1, 1, {255, 255, 255, 255}};
    std::vector<const engine::Image*> sources;
    for (const ImageKey& key : imageKeys_) sources.push_back(&scene_.images[key.image]);
    sources.push_back(&white);
    std::vector<std::vector<MipLevel>> layouts;
    for (const engine::Image* image : sources) layouts.push_back(mipLayout(image->width, image->height));

    // Two staging buffers, each as large as the largest single upload, take
    // turns: the CPU builds one image's mip chain while the device copies
    // the previous one. First touches of fresh memory are expensive (page
    // faults), so two reused buffers beat one that holds everything.
    VkDeviceSize largest = vertexBytes + indexBytes;
    for (const auto& layout : layouts) largest = std::max<VkDeviceSize>(largest, mipChainBytes(layout));
    std::array<Buffer, 2> staging;
    std::array<OneShotCommands, 2> commands{OneShotCommands(context), OneShotCommands(context)};
    for (Buffer& buffer : staging) buffer = Buffer(context, largest, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);

    auto* bytes = static_cast<uint8_t*>(staging[0].mapped());
    std::memcpy(bytes, scene_.vertices.data(), vertexBytes);
    std::memcpy(bytes + vertexBytes, scene_.indices.data(), indexBytes);
    commands[0].submit([&](VkCommandBuffer cmd) {
        VkBufferCopy vertexCopy{0, 0, vertexBytes};
        if (vertexBytes) vkCmdCopyBuffer(cmd, staging[0].handle(), vertices_.handle(), 1, &vertexCopy);
        VkBufferCopy indexCopy{vertexBytes, 0, indexBytes};
        if (indexBytes) vkCmdCopyBuffer(cmd, staging[0].handle(), indices_.handle(), 1, &indexCopy);
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = 1;
        dependency.pMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(cmd, &dependency);
    });

    for (size_t i = 0; i < sources.size(); ++i) {
        const size_t slot = (i + 1) % 2;
        commands[slot].wait();
        const bool srgb = i < imageKeys_.size() && imageKeys_[i].srgb;
        writeMipChain(sources[i]->rgba8.data(), srgb, layouts[i], static_cast<uint8_t*>(staging[slot].mapped()));
        // Decoded pixels are not needed once staged: freeing them now lets
        // the allocator hand their pages to the next images.
        if (i < imageKeys_.size()) {
            const int sceneImage = imageKeys_[i].image;
            bool usedLater = std::any_of(imageKeys_.begin() + long(i) + 1, imageKeys_.end(),
                                         [&](const ImageKey& k) { return k.image == sceneImage; });
            if (!usedLater) std::vector<uint8_t>().swap(scene_.images[sceneImage].rgba8);
        }

        ImageDesc desc;
        desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
        desc.width = layouts[i][0].width;
        desc.height = layouts[i][0].height;
        desc.mipLevels = uint32_t(layouts[i].size());
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        images_.emplace_back(context, desc);
        const GpuImage& image = images_.back();

        commands[slot].submit([&](VkCommandBuffer cmd) {
            imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                               VK_ACCESS_2_TRANSFER_WRITE_BIT});
            std::vector<VkBufferImageCopy> regions;
            for (uint32_t level = 0; level < desc.mipLevels; ++level) {
                const MipLevel& m = layouts[i][level];
                VkBufferImageCopy region{};
                region.bufferOffset = m.offset;
                region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
                region.imageExtent = {m.width, m.height, 1};
                regions.push_back(region);
            }
            vkCmdCopyBufferToImage(cmd, staging[slot].handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   uint32_t(regions.size()), regions.data());
            imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                               VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        });
    }
    commands[0].wait();
    commands[1].wait();
}

void GpuScene::createSamplers(const Context& context, const GpuSceneOptions& options) {
    for (const engine::Sampler& s : scene_.samplers) samplers_.push_back(createSampler(context, s, options.maxAnisotropy));
    samplers_.push_back(createSampler(context, engine::Sampler{}, options.maxAnisotropy));
}

void GpuScene::createMaterials(const Context& context, VkDescriptorSetLayout materialLayout) {
    VkDevice device = context.device();
    std::vector<const Material*> materials;
    for (const Material& m : scene_.materials) materials.push_back(&m);
    materials.push_back(&scene_.defaultMaterial);

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    const VkDeviceSize stride = (sizeof(gpu::MaterialUniforms) + alignment - 1) / alignment * alignment;
    materialUniforms_ = Buffer(context, stride * materials.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    for (size_t i = 0; i < materials.size(); ++i) {
        gpu::MaterialUniforms u = packMaterial(*materials[i]);
        std::memcpy(static_cast<uint8_t*>(materialUniforms_.mapped()) + i * stride, &u, sizeof(u));
    }

    const uint32_t count = uint32_t(materials.size());
    std::array<VkDescriptorPoolSize, 2> sizes = {{{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, count},
                                                  {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count * gpu::kTextureSlots}}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = count;
    poolInfo.poolSizeCount = uint32_t(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
    descriptorPool_ = DescriptorPool(device, pool);

    std::vector<VkDescriptorSetLayout> layouts(count, materialLayout);
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = pool;
    allocInfo.descriptorSetCount = count;
    allocInfo.pSetLayouts = layouts.data();
    materialSets_.resize(count);
    VK_CHECK(vkAllocateDescriptorSets(device, &allocInfo, materialSets_.data()));

    const VkSampler defaultSampler = samplers_.back().get();
    const VkImageView whiteView = images_.back().view();
    for (uint32_t i = 0; i < count; ++i) {
        const Material& m = *materials[i];
        VkDescriptorBufferInfo bufferInfo{materialUniforms_.handle(), i * stride, sizeof(gpu::MaterialUniforms)};
        const auto slots = slotTextures(m);
        std::array<VkDescriptorImageInfo, gpu::kTextureSlots> imageInfos;
        for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
            const TextureRef& ref = *slots[slot].ref;
            imageInfos[slot] = {defaultSampler, whiteView, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            if (!ref.present()) continue;
            const Texture& texture = scene_.textures[ref.texture];
            imageInfos[slot].imageView = images_[gpuImageFor(texture.image, slots[slot].srgb)].view();
            if (texture.sampler >= 0) imageInfos[slot].sampler = samplers_[texture.sampler].get();
        }
        std::array<VkWriteDescriptorSet, 2> writes{};
        writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[0].dstSet = materialSets_[i];
        writes[0].dstBinding = 0;
        writes[0].descriptorCount = 1;
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[0].pBufferInfo = &bufferInfo;
        writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[1].dstSet = materialSets_[i];
        writes[1].dstBinding = 1;
        writes[1].descriptorCount = gpu::kTextureSlots;  // bindings 1..5 are consecutive, so one write fills them
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[1].pImageInfo = imageInfos.data();
        vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
}

VkDescriptorSet GpuScene::materialSet(int material) const {
    return material >= 0 && material < int(scene_.materials.size()) ? materialSets_[material] : materialSets_.back();
}

}  // namespace engine
