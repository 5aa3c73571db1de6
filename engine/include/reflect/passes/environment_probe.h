#pragma once
// A live environment probe's images: an RGBA16F cube map with a full mip
// chain (six 2D views of each level it renders into, one cube view to sample),
// and the depth buffer its face passes share. The renderer records the
// passes (Renderer::record); this class records the barriers around them and
// the mip chains after them, for any subset of the faces. With GGX levels, a
// second cube holds what surfaces sample: the chain prefiltered from the
// first's box-filtered one (passes/probe_filter.h), with its views and sets.
// With a paraboloid map drawn directly (ParaboloidCapture::Warp) the map is
// what the passes draw into and surfaces sample; the cube shrinks to one
// texel, bound only because the environment set has a cube binding.
// A cube map probe can also capture coarse: faces drawn at size >> L into
// level L, their chain from there; surfaces then read no level sharper than
// its coarsest face's (ProbeSchedule::coarsestLevel).

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/scene/render_settings.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class EnvironmentAtlas;
class LevelTargets;

constexpr VkFormat kProbeColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

class EnvironmentProbe {
public:
    // With GGX levels, those that surfaces of at most `roughest` roughness
    // read are prefiltered; a probe that only mirrors read needs none.
    // With sphere or paraboloid maps, `map` of what surfaces reflect is made
    // too; a paraboloid map drawn directly (ParaboloidCapture::Warp) instead
    // of the cube, which then has one texel: the environment set binds it,
    // the shaders never read it.
    EnvironmentProbe(const Context& context, uint32_t size, MipFilter filter = MipFilter::Box, float roughest = 1.0f,
                     EnvironmentMap map = EnvironmentMap::Cube,
                     ParaboloidCapture capture = ParaboloidCapture::Resample);
    ~EnvironmentProbe();

    uint32_t size() const { return size_; }
    // Its paraboloid map is drawn directly, not resampled from the cube.
    bool warped() const;
    // The capture and its box-filtered chain; SHADER_READ_ONLY_OPTIMAL between updates.
    const GpuImage& cube() const { return cube_; }
    // What surfaces reflect: the GGX-prefiltered cube, or with box levels the capture's own.
    bool prefiltered() const { return filtered_.handle() != VK_NULL_HANDLE; }
    const GpuImage& sampled() const { return prefiltered() ? filtered_ : cube_; }
    // The prefiltered levels, 1 to filteredLevels() (what reads more has none).
    uint32_t filteredLevels() const;
    const LevelTargets& filterTargets() const { return *filterTargets_; }
    // The sphere or paraboloid map surfaces read (resampled from sampled(),
    // or drawn directly); nullptr with cube maps.
    const EnvironmentAtlas* atlas() const { return atlas_.get(); }
    // Of all its images, mip chains included.
    uint64_t memoryBytes() const;
    // Where a face is drawn: level 0, or up to coarsestCaptureLevel() for a coarse capture.
    VkImageView faceView(int face, uint32_t level = 0) const { return faceViews_[level][face].get(); }
    // Coarse captures are no smaller than this, and only cube map probes take them.
    static constexpr uint32_t kSmallestCoarseFace = 32;
    uint32_t coarsestCaptureLevel() const { return uint32_t(faceViews_.size() - 1); }
    const GpuImage& depth() const { return depth_; }
    VkSampler sampler() const { return sampler_.get(); }

    // The faces a capture redraws, a bit per face (bit f: face f); the others
    // keep their images, mip chain included.
    static constexpr uint32_t kAllFaces = 0x3f;

    // Level `level` (0, or a coarse capture's) of each face in `faces` becomes a
    // colour attachment, after every earlier read of it (the last frame's
    // sampling, its mip blits).
    void beginCapture(VkCommandBuffer cmd, uint32_t faces, uint32_t level = 0) const;
    // The depth buffer, cleared by the pass that follows, after the previous
    // face's depth tests.
    void beginFace(VkCommandBuffer cmd) const;
    // After those faces' passes: each of their levels below `level` is
    // blitted from the one above (a box filter, face by face), level 0 (of a
    // full-size capture) copied to the prefiltered cube, then they are made
    // ready for fragment and compute shaders again.
    void finishCapture(VkCommandBuffer cmd, uint32_t faces, uint32_t level = 0) const;

private:
    void createPrefilteredCube(const Context& context, uint32_t levels);
    // With GGX levels: level 0 of `face`, as captured, into the prefiltered cube.
    void copyLevel0(VkCommandBuffer cmd, uint32_t face) const;

    uint32_t size_;
    GpuImage cube_;
    GpuImage depth_;
    std::vector<std::array<ImageView, 6>> faceViews_;  // [level][face], to coarsestCaptureLevel()
    GpuSampler sampler_;
    // With GGX levels:
    GpuImage filtered_;
    std::unique_ptr<LevelTargets> filterTargets_;
    std::unique_ptr<EnvironmentAtlas> atlas_;
};

}  // namespace engine
