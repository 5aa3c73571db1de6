#include "reflect/upload/gpu_scene.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "base/heap.h"
#include "reflect/base/error.h"
#include "reflect/image/mip_chain.h"
#include "reflect/scene/packed_occlusion.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "upload/material_model.h"
#include "upload/staging_ring.h"

namespace engine {
namespace {

// The stand-ins for absent textures, after the scene's images in images_.
constexpr size_t kWhiteLinear = 0, kWhiteSrgb = 1, kFlatNormal = 2;

// A stand-in for absent textures: 2x2 of one texel, so two levels.
engine::Image standInImage(const char* name, std::array<uint8_t, 4> texel) {
    engine::Image image{name, 2, 2, {}};
    for (int i = 0; i < 4; ++i) image.rgba8.insert(image.rgba8.end(), texel.begin(), texel.end());
    return image;
}

VkFilter toVk(Filter f) { return f == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode toVk(Wrap w) {
    switch (w) {
        case Wrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case Wrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

GpuSampler samplerFor(const Context& context, const engine::Sampler& s, float maxAnisotropy) {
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
    return createSampler(context.device(), info);
}

void stageBuffer(StagingRing& staging, const void* data, VkDeviceSize bytes, VkBuffer destination) {
    for (VkDeviceSize done = 0; done < bytes;) {
        const VkDeviceSize piece = std::min(bytes - done, staging.slotBytes());
        const StagingRing::Piece room = staging.reserve(piece);
        std::memcpy(room.data, static_cast<const uint8_t*>(data) + done, piece);
        const VkBufferCopy copy{room.offset, done, piece};
        vkCmdCopyBuffer(room.cmd, room.buffer, destination, 1, &copy);
        done += piece;
    }
}

// One mip level, in pieces of whole rows; the first piece of an image also
// makes it a copy destination.
void stageLevel(StagingRing& staging, const uint8_t* texels, const MipLevel& level, uint32_t mipLevel,
                VkImage image, bool& first) {
    const VkDeviceSize rowBytes = VkDeviceSize(level.width) * 4;
    const uint32_t rowsPerPiece = uint32_t(std::min<VkDeviceSize>(staging.slotBytes() / rowBytes, level.height));
    for (uint32_t row = 0; row < level.height; row += rowsPerPiece) {
        const uint32_t rows = std::min(rowsPerPiece, level.height - row);
        const StagingRing::Piece room = staging.reserve(rows * rowBytes);
        std::memcpy(room.data, texels + row * rowBytes, rows * rowBytes);
        if (first) {
            imageBarrier(room.cmd, {image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                    VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                                    VK_ACCESS_2_TRANSFER_WRITE_BIT});
            first = false;
        }
        VkBufferImageCopy region{};
        region.bufferOffset = room.offset;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mipLevel, 0, 1};
        region.imageOffset = {0, int32_t(row), 0};
        region.imageExtent = {level.width, rows, 1};
        vkCmdCopyBufferToImage(room.cmd, room.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    }
}

}  // namespace

GpuScene::GpuScene(const Context& context, Scene scene, const GpuSceneOptions& options)
    : scene_(std::move(scene)), deformation_(options.deformation) {
    packOcclusion(scene_);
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
    // Their pages (also those of the images packOcclusion replaced) go back
    // before the upload: the upload's allocations, of other sizes, reused
    // only part of them, and DamagedHelmet's peak was 280 MiB against 262.
    returnFreedMemory();
    placePosedVertices(context);
    uploadBuffersAndImages(context, options.stagingSlotBytes);
    createSamplers(context, options);
    createMaterials(context, options.sharedPipelines);
}

GpuScene::~GpuScene() = default;
GpuScene::GpuScene(GpuScene&&) noexcept = default;

void GpuScene::placePosedVertices(const Context& context) {
    firstDeformed_.assign(scene_.meshInstances.size(), -1);
    // The deformation shader addresses the whole vertex buffer, the scene's
    // vertices and the posed ones, as one storage buffer of floats.
    const size_t limit = std::min<size_t>({size_t(INT32_MAX), (size_t{1} << 32) / sizeof(Vertex),
                                           context.properties().limits.maxStorageBufferRange / sizeof(Vertex)});
    const bool copies = deformation_ == DeformationStage::ComputePass;
    size_t next = scene_.vertices.size();
    for (size_t i = 0; i < scene_.meshInstances.size(); ++i) {
        const MeshInstance& instance = scene_.meshInstances[i];
        if (!instance.deformed()) continue;
        firstDeformed_[i] = int(deformed_.size());
        const Mesh& mesh = scene_.meshes[size_t(instance.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const Primitive& primitive = mesh.primitives[p];
            if (!copies) {
                deformed_.push_back({uint32_t(i), uint32_t(p), primitive.firstVertex});
                continue;
            }
            if (next + primitive.vertexCount > limit)
                throw Error("the scene's vertices and its skinned and morphed instances' posed copies of theirs are "
                            "more than the " + std::to_string(limit) + " vertices this device can deform");
            deformed_.push_back({uint32_t(i), uint32_t(p), uint32_t(next)});
            next += primitive.vertexCount;
        }
    }
    posedVertices_ = uint32_t(next - scene_.vertices.size());
}

int GpuScene::deformedIndex(uint32_t instance, const Primitive* primitive) const {
    const int first = firstDeformed_[instance];
    if (first < 0) return -1;
    return first + int(primitive - scene_.meshes[size_t(scene_.meshInstances[instance].mesh)].primitives.data());
}

int32_t GpuScene::vertexOffset(uint32_t instance, const Primitive* primitive) const {
    const int index = deformedIndex(instance, primitive);
    if (index < 0) return 0;
    return int32_t(deformed_[size_t(index)].posedFirstVertex) - int32_t(primitive->firstVertex);
}

int GpuScene::gpuImageFor(int image, bool srgb) const {
    auto it = std::find(imageKeys_.begin(), imageKeys_.end(), ImageKey{image, srgb});
    return int(it - imageKeys_.begin());
}

void GpuScene::uploadBuffersAndImages(const Context& context, VkDeviceSize stagingSlotBytes) {
    const VkDeviceSize vertexBytes = scene_.vertices.size() * sizeof(Vertex);
    const VkDeviceSize posedBytes = VkDeviceSize(posedVertices_) * sizeof(Vertex);
    const VkDeviceSize indexBytes = scene_.indices.size() * sizeof(uint32_t);
    const VkDeviceSize influenceBytes = scene_.skinInfluences.size() * sizeof(SkinInfluences);
    const VkDeviceSize morphBytes = scene_.morphDeltas.size() * sizeof(MorphDelta);
    const bool deforms = !deformed_.empty();
    const VkBufferUsageFlags storage = deforms ? VK_BUFFER_USAGE_STORAGE_BUFFER_BIT : 0;
    vertices_ = Buffer(context, std::max<VkDeviceSize>(vertexBytes + posedBytes, 4),
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | storage,
                       false);
    indices_ = Buffer(context, std::max<VkDeviceSize>(indexBytes, 4),
                      VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    if (deforms) {
        // Never empty, so that the deformation pass can always bind them.
        const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        influences_ = Buffer(context, std::max<VkDeviceSize>(influenceBytes, sizeof(SkinInfluences)), usage, false);
        morphDeltas_ = Buffer(context, std::max<VkDeviceSize>(morphBytes, sizeof(MorphDelta)), usage, false);
    }

    // The images to upload: each scene image in each colour space it is used
    // in, then the stand-ins for absent textures, shaped as a typical texture
    // is, so that lavapipe compiles no shader again for them
    // (upload/shared_variants.h): white, linear and sRGB, and a flat normal.
    // That is stored as 127, 127, 255, the texel the shaders read for a
    // material without a normal map; with the normal scale of 0 its material
    // then gets, it is exactly flat.
    static const engine::Image white = standInImage("white", {255, 255, 255, 255});
    static const engine::Image flatNormal = standInImage("flat normal", {127, 127, 255, 255});
    std::vector<const engine::Image*> sources;
    for (const ImageKey& key : imageKeys_) sources.push_back(&scene_.images[key.image]);
    sources.push_back(&white);
    sources.push_back(&white);
    sources.push_back(&flatNormal);
    std::vector<std::vector<MipLevel>> layouts;
    size_t largestTail = 0;
    uint32_t widest = 1;
    for (const engine::Image* image : sources) {
        layouts.push_back(mipLayout(image->width, image->height));
        largestTail = std::max(largestTail, mipTailBytes(layouts.back()));
        widest = std::max(widest, image->width);
    }

    // Pieces are whole rows, so a slot holds at least the widest one.
    StagingRing staging(context, std::max<VkDeviceSize>(stagingSlotBytes, VkDeviceSize(widest) * 4));
    stagingBytes_ = 2 * staging.slotBytes();
    stageBuffer(staging, scene_.vertices.data(), vertexBytes, vertices_.handle());
    stageBuffer(staging, scene_.indices.data(), indexBytes, indices_.handle());
    if (deforms) {
        stageBuffer(staging, scene_.skinInfluences.data(), influenceBytes, influences_.handle());
        stageBuffer(staging, scene_.morphDeltas.data(), morphBytes, morphDeltas_.handle());
        std::vector<SkinInfluences>().swap(scene_.skinInfluences);
        std::vector<MorphDelta>().swap(scene_.morphDeltas);
    }
    memoryBarrier(staging.commands(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                  VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);

    // The levels below level 0 are built from the decoded pixels into host
    // memory of their own (reused from image to image), which the CPU reads
    // back as it filters: staging memory may be write-combined.
    std::vector<uint8_t> tail(largestTail);
    for (size_t i = 0; i < sources.size(); ++i) {
        const std::vector<MipLevel>& levels = layouts[i];
        const bool srgb = i < imageKeys_.size() ? imageKeys_[i].srgb : i == imageKeys_.size() + kWhiteSrgb;
        ImageDesc desc;
        desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
        desc.width = levels[0].width;
        desc.height = levels[0].height;
        desc.mipLevels = uint32_t(levels.size());
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        images_.emplace_back(context, desc);
        const VkImage image = images_.back().handle();

        writeMipTail(sources[i]->rgba8.data(), srgb, levels, tail.data());
        bool first = true;
        stageLevel(staging, sources[i]->rgba8.data(), levels[0], 0, image, first);
        // Decoded pixels are not needed once level 0 is staged: freeing them
        // now lets the next images' memory take their pages.
        if (i < imageKeys_.size()) {
            const int sceneImage = imageKeys_[i].image;
            bool usedLater = std::any_of(imageKeys_.begin() + long(i) + 1, imageKeys_.end(),
                                         [&](const ImageKey& k) { return k.image == sceneImage; });
            if (!usedLater) std::vector<uint8_t>().swap(scene_.images[sceneImage].rgba8);
        }
        for (uint32_t level = 1; level < levels.size(); ++level)
            stageLevel(staging, tail.data() + (levels[level].offset - levels[1].offset), levels[level], level, image,
                       first);
        imageBarrier(staging.commands(),
                     {image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    }
    staging.finish();
    // The decoded pixels and the staging buffers are gone: on lavapipe,
    // where device memory comes from the heap, the heap's free pages go back
    // now rather than at exit.
    returnFreedMemory();
}

void GpuScene::createSamplers(const Context& context, const GpuSceneOptions& options) {
    // One sampler for each distinct one, so that materials whose samplers
    // only look different can share pipelines.
    std::vector<engine::Sampler> distinct;
    auto indexOf = [&](const engine::Sampler& s) {
        const auto found = std::find(distinct.begin(), distinct.end(), s);
        if (found != distinct.end()) return size_t(found - distinct.begin());
        distinct.push_back(s);
        samplers_.push_back(samplerFor(context, s, options.maxAnisotropy));
        return distinct.size() - 1;
    };
    for (const engine::Sampler& s : scene_.samplers) samplerOf_.push_back(indexOf(s));
    samplerOf_.push_back(indexOf(engine::Sampler{}));
}

void GpuScene::createMaterials(const Context& context, bool sharedPipelines) {
    std::vector<const Material*> materials;
    for (const Material& m : scene_.materials) materials.push_back(&m);
    materials.push_back(&scene_.defaultMaterial);
    const size_t defaultSampler = samplerOf_.back();
    auto imageOf = [&](const TextureRef& ref, bool srgb) {
        const Texture& texture = scene_.textures[ref.texture];
        const engine::Image& image = scene_.images[texture.image];
        TextureKey key;
        key.sampler = samplers_[texture.sampler >= 0 ? samplerOf_[size_t(texture.sampler)] : defaultSampler].get();
        key.powerOfTwoWidth = std::has_single_bit(image.width);
        key.powerOfTwoHeight = std::has_single_bit(image.height);
        key.mipmapped = image.width > 1 || image.height > 1;
        return SlotImage{images_[gpuImageFor(texture.image, srgb)].view(), key};
    };
    const size_t standIns = imageKeys_.size();
    materialSets_ = std::make_unique<MaterialSets>(
        context, materials, imageOf, sharedPipelines,
        StandIns{images_[standIns + kWhiteLinear].view(), images_[standIns + kWhiteSrgb].view(),
                 images_[standIns + kFlatNormal].view(), samplers_[defaultSampler].get()});
}

size_t GpuScene::materialSlot(int material) const {
    return material >= 0 && material < int(scene_.materials.size()) ? size_t(material) : scene_.materials.size();
}

VkDescriptorSet GpuScene::materialSet(int material) const { return materialSets_->set(materialSlot(material)); }

const MaterialVariant& GpuScene::materialVariant(int material) const {
    return materialSets_->variant(materialSlot(material));
}

const std::vector<MaterialVariant>& GpuScene::materialVariants() const { return materialSets_->variants(); }

}  // namespace engine
