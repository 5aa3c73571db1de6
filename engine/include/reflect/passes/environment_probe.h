#pragma once
// A live environment probe's images: an RGBA16F cube map with a full mip
// chain (six 2D views of level 0 to render into, one cube view to sample),
// and the depth buffer its face passes share. The renderer records the
// passes (Renderer::record); this class records the barriers around them and
// the mip chains after them, for any subset of the faces.

#include <array>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

constexpr VkFormat kProbeColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

class EnvironmentProbe {
public:
    EnvironmentProbe(const Context& context, uint32_t size);

    uint32_t size() const { return cube_.desc().width; }
    const GpuImage& cube() const { return cube_; }  // SHADER_READ_ONLY_OPTIMAL between updates
    VkImageView faceView(int face) const { return faceViews_[face].get(); }
    const GpuImage& depth() const { return depth_; }
    VkSampler sampler() const { return sampler_.get(); }

    // The faces a capture redraws, a bit per face (bit f: face f); the others
    // keep their images, mip chain included.
    static constexpr uint32_t kAllFaces = 0x3f;

    // Level 0 of each face in `faces` becomes a colour attachment, after
    // every earlier read of it (the last frame's sampling, its mip blits).
    void beginCapture(VkCommandBuffer cmd, uint32_t faces) const;
    // The depth buffer, cleared by the pass that follows, after the previous
    // face's depth tests.
    void beginFace(VkCommandBuffer cmd) const;
    // After those faces' passes: each of their levels is blitted from the one
    // above (a box filter, face by face), then they are made ready for
    // fragment shaders again.
    void finishCapture(VkCommandBuffer cmd, uint32_t faces) const;

private:
    GpuImage cube_;
    GpuImage depth_;
    std::array<ImageView, 6> faceViews_;
    GpuSampler sampler_;
};

}  // namespace engine
