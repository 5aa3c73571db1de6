#pragma once
// The GGX prefilter of live probes (shaders/probe_filter.comp): after a
// capture, every level but 0 (the capture's own, copied by
// EnvironmentProbe::finishCapture) of the probe's prefiltered cube is made
// from its box-filtered chain: the faces captured again, and the strips of
// the faces around them that a texel's lobe reaches across an edge from
// (engine::prefilterReach).

#include <vulkan/vulkan.h>

#include "reflect/vulkan/resources.h"

namespace engine {

class EnvironmentProbe;

class ProbeFilter {
public:
    explicit ProbeFilter(VkDevice device);

    // Levels 1 and up of `probe`'s prefiltered cube, after the capture of
    // `changedFaces` (a bit a face) and its mip blits
    // (EnvironmentProbe::finishCapture); they are then ready for fragment
    // shaders.
    void record(VkCommandBuffer cmd, const EnvironmentProbe& probe, uint32_t changedFaces) const;

private:
    DescriptorSetLayout setLayout_;
    PipelineLayout layout_;
    Pipeline pipeline_;
};

}  // namespace engine
