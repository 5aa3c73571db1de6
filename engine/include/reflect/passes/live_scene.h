#pragma once
// A scene as the renderer draws it: its GpuScene and what belongs to that
// scene alone, the live probes chosen in it (their cube maps, their
// bindings, the mesh instance each belongs to), the uniforms of its passes
// and, for skinned or morphed instances, its deformation pass. It owns its GpuScene, so its probes can only be drawn with it.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "reflect/environment/environment_map.h"
#include "reflect/scene/probe_schedule.h"
#include "reflect/scene/probe_sites.h"
#include "reflect/upload/gpu_scene.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;
class DeformPass;
class EnvironmentBinding;
class EnvironmentProbe;
class PassUniforms;

class LiveScene {
public:
    // Chooses the scene's probes (chooseProbeSites) and makes their images.
    // Throws Error for bad options.
    LiveScene(const Context& context, GpuScene scene, const ProbeOptions& probes);
    // Without probes: every surface reflects the static environment.
    LiveScene(const Context& context, GpuScene scene);
    ~LiveScene();  // once the device no longer uses the scene
    LiveScene(const LiveScene&) = delete;
    LiveScene& operator=(const LiveScene&) = delete;

    const GpuScene& gpu() const { return gpu_; }
    const Scene& scene() const { return gpu_.scene(); }
    // For posing (animateScene) between frames: transforms may change, the
    // meshes, materials and textures on the GPU may not.
    Scene& scene() { return gpu_.scene(); }

    uint32_t probeCount() const { return uint32_t(probes_.size()); }
    uint32_t probeSize() const { return options_.size; }
    MipFilter probeMipFilter() const { return options_.mipFilter; }
    EnvironmentMap probeEnvironmentMap() const { return options_.environmentMap; }
    ParaboloidCapture probeParaboloidCapture() const { return options_.paraboloidCapture; }
    // How many objects wanted a probe beyond kMaxProbes (and have none).
    size_t probesLeftOut() const { return probesLeftOut_; }
    const EnvironmentProbe& probe(uint32_t probe) const { return *probes_[probe]; }
    uint64_t probeMemoryBytes() const;  // of every probe's images
    int probeOwner(uint32_t probe) const { return sites_[probe].instance; }
    // The room a probe's reflections are projected onto; nullopt: none.
    const std::optional<Bounds>& probeBox(uint32_t probe) const { return sites_[probe].box; }
    // Where a probe captures from, as the scene is posed now.
    glm::vec3 probeCentre(uint32_t probe) const;
    // The near plane of every probe face, fixed from the scene's bounds as
    // loaded: bounds that move with an animation must not change every face's
    // projection, and with it its content key, every frame.
    float probeNearPlane() const { return probeNearPlane_; }
    // The probe a mesh instance reflects, -1 for none, and its set: what
    // surfaces read (EnvironmentProbe::sampled), or while the probe holds a
    // coarse capture (ProbeSchedule::coarsestLevel) its box chain, since its
    // prefiltered cube is made again only from full-size captures.
    int probeOf(uint32_t instance) const { return probeOfInstance_[instance]; }
    VkDescriptorSet probeEnvironment(uint32_t instance) const;
    // Which of the probes' faces each frame captures, and how many so far.
    ProbeSchedule& probeSchedule() { return schedule_; }
    const ProbeSchedule& probeSchedule() const { return schedule_; }
    PassUniforms& uniforms() { return *uniforms_; }
    const PassUniforms& uniforms() const { return *uniforms_; }
    // nullptr when nothing in the scene deforms.
    DeformPass* deformPass() { return deform_.get(); }
    const DeformPass* deformPass() const { return deform_.get(); }

    // Level 0 of a probe's last capture; waits for the device to be idle.
    CubeFaces readProbe(uint32_t probe) const;

private:
    LiveScene(const Context& context, GpuScene scene, const ProbeOptions& probes, bool withProbes);

    const Context& context_;
    GpuScene gpu_;
    ProbeOptions options_;
    size_t probesLeftOut_ = 0;
    float probeNearPlane_ = 1e-5f;
    std::vector<ProbeSite> sites_;
    DescriptorSetLayout probeLayout_;  // of the probes' sets, kept while they are
    std::vector<std::unique_ptr<EnvironmentProbe>> probes_;
    std::vector<std::unique_ptr<EnvironmentBinding>> bindings_;
    std::vector<std::unique_ptr<EnvironmentBinding>> boxChainBindings_;  // of prefiltered probes that capture coarse
    std::vector<int> probeOfInstance_;  // per mesh instance: its probe, or -1
    std::unique_ptr<PassUniforms> uniforms_;
    std::unique_ptr<DeformPass> deform_;
    ProbeSchedule schedule_;
};

}  // namespace engine
