#include "reflect/output/cube_readback.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"

namespace engine {

CubeFaces readCubeFaces(const Context& context, const GpuImage& cube, uint32_t level) {
    const uint32_t size = std::max(1u, cube.desc().width >> level);
    const size_t texelsPerFace = size_t(size) * size;
    Buffer buffer(context, 6 * texelsPerFace * sizeof(uint64_t), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                  BufferLifetime::Transient);
    OneShotCommands commands(context);
    commands.run([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, {cube.handle(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                               VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                           {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, 6}});
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 6};
        region.imageExtent = {size, size, 1};
        vkCmdCopyImageToBuffer(cmd, cube.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.handle(), 1, &region);
        copiedToHostBarrier(cmd, buffer.handle());
        imageBarrier(cmd, {cube.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, 6}});
    });
    CubeFaces faces;
    faces.size = size;
    const auto* halves = static_cast<const uint64_t*>(buffer.mapped());
    for (int face = 0; face < 6; ++face) {
        faces.levels0[face].resize(texelsPerFace);
        for (size_t i = 0; i < texelsPerFace; ++i)
            faces.levels0[face][i] = glm::unpackHalf4x16(halves[face * texelsPerFace + i]);
    }
    return faces;
}

}  // namespace engine
