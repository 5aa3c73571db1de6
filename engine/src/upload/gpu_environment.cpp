#include "reflect/upload/gpu_environment.h"

#include <cstring>

#include <glm/gtc/packing.hpp>

#include "reflect/base/error.h"
#include "reflect/image/mip_chain.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"

namespace engine {

GpuEnvironment::GpuEnvironment(const Context& context, const CubeFaces& cube, MipFilter filter)
    : irradiance_(irradianceCoefficients(cube)) {
    if (cube.size == 0 || (cube.size & (cube.size - 1)))
        throw Error("environment cube size " + std::to_string(cube.size) + " is not a power of two");
    const auto levels = mipLayout(cube.size, cube.size);  // the sizes; the faces pack below
    ImageDesc desc;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = desc.height = cube.size;
    desc.mipLevels = uint32_t(levels.size());
    desc.cube = true;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    image_ = GpuImage(context, desc);

    // Every level of every face, as half floats, one after another.
    const CubeLevels filtered = filteredLevels(cube, filter);
    std::vector<uint64_t> texels;
    std::vector<VkBufferImageCopy> regions;
    for (uint32_t face = 0; face < 6; ++face) {
        for (uint32_t l = 0; l < desc.mipLevels; ++l) {
            const uint32_t size = levels[l].width;
            const std::vector<glm::vec4>& level = filtered.levels[l][face];
            VkBufferImageCopy region{};
            region.bufferOffset = texels.size() * sizeof(uint64_t);
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, face, 1};
            region.imageExtent = {size, size, 1};
            regions.push_back(region);
            for (const glm::vec4& t : level) texels.push_back(glm::packHalf4x16(t));
        }
    }
    Buffer staging(context, texels.size() * sizeof(uint64_t), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true,
                   BufferLifetime::Transient);
    std::memcpy(staging.mapped(), texels.data(), texels.size() * sizeof(uint64_t));
    OneShotCommands commands(context);
    commands.run([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, {image_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT});
        vkCmdCopyBufferToImage(cmd, staging.handle(), image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               uint32_t(regions.size()), regions.data());
        imageBarrier(cmd, {image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    });
    sampler_ = createEnvironmentSampler(context);
}

GpuSampler createEnvironmentSampler(const Context& context) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = VK_LOD_CLAMP_NONE;
    return createSampler(context.device(), info);
}

}  // namespace engine
