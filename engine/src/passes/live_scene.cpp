#include "reflect/passes/live_scene.h"

#include <algorithm>

#include "passes/deform_pass.h"
#include "passes/environment_binding.h"
#include "passes/pass_uniforms.h"
#include "reflect/base/error.h"
#include "reflect/output/cube_readback.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/passes/renderer.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/vk_check.h"

namespace engine {

LiveScene::LiveScene(const Context& context, GpuScene scene) : LiveScene(context, std::move(scene), {}, false) {}

LiveScene::LiveScene(const Context& context, GpuScene scene, const ProbeOptions& probes)
    : LiveScene(context, std::move(scene), probes, true) {}

LiveScene::LiveScene(const Context& context, GpuScene scene, const ProbeOptions& probes, bool withProbes)
    : context_(context), gpu_(std::move(scene)), options_(probes) {
    if (withProbes) sites_ = chooseProbeSites(gpu_.scene(), options_, &probesLeftOut_);
    // Near enough that neighbours of the probe's owner are not clipped even
    // in a large scene; reversed float depth with an infinite far plane stays
    // precise over far larger ratios than this.
    const Bounds& bounds = gpu_.scene().bounds;
    probeNearPlane_ = std::max(1e-6f, 1e-5f * (bounds.empty() ? 1.0f : glm::length(bounds.max - bounds.min)));
    probeLayout_ = createEnvironmentSetLayout(context.device());
    probeOfInstance_.assign(gpu_.scene().meshInstances.size(), -1);
    for (size_t i = 0; i < sites_.size(); ++i) {
        probes_.push_back(std::make_unique<EnvironmentProbe>(context, options_.size, options_.mipFilter,
                                                             sites_[i].roughness, options_.environmentMap,
                                                             options_.paraboloidCapture));
        const EnvironmentProbe& probe = *probes_.back();
        bindings_.push_back(std::make_unique<EnvironmentBinding>(context, probeLayout_.get()));
        bindings_.back()->bind(context.device(), probe.sampled(), probe.atlas(), probe.sampler());
        boxChainBindings_.push_back(nullptr);
        if (probe.prefiltered() && probe.coarsestCaptureLevel() > 0) {
            boxChainBindings_.back() = std::make_unique<EnvironmentBinding>(context, probeLayout_.get());
            boxChainBindings_.back()->bind(context.device(), probe.cube(), probe.atlas(), probe.sampler());
        }
        probeOfInstance_[sites_[i].instance] = int(i);
    }
    uniforms_ = std::make_unique<PassUniforms>(context, Renderer::kFramesInFlight, probeCount());
    if (!gpu_.deformedPrimitives().empty())
        deform_ = std::make_unique<DeformPass>(context, gpu_, Renderer::kFramesInFlight);
    schedule_ = ProbeSchedule(probeCount());
}

LiveScene::~LiveScene() = default;

glm::vec3 LiveScene::probeCentre(uint32_t probe) const {
    const Scene& s = gpu_.scene();
    return options_.position.value_or(instanceCentre(s, s.meshInstances[sites_[probe].instance]));
}

uint64_t LiveScene::probeMemoryBytes() const {
    uint64_t total = 0;
    for (const auto& probe : probes_) total += probe->memoryBytes();
    return total;
}

VkDescriptorSet LiveScene::probeEnvironment(uint32_t instance) const {
    const int probe = probeOfInstance_[instance];
    if (probe < 0) return VK_NULL_HANDLE;
    if (boxChainBindings_[probe] && schedule_.coarsestLevel(uint32_t(probe)) > 0)
        return boxChainBindings_[probe]->set();
    return bindings_[probe]->set();
}

CubeFaces LiveScene::readProbe(uint32_t probe) const {
    if (probe >= probes_.size()) throw Error("probe " + std::to_string(probe) + " does not exist");
    if (probes_[probe]->warped()) throw Error("probe " + std::to_string(probe) + " draws a paraboloid map, not a cube");
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    return readCubeFaces(context_, probes_[probe]->cube());
}

}  // namespace engine
