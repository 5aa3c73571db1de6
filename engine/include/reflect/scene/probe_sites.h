#pragma once
// Which objects get a live environment probe, and where it sits.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"

namespace engine {

// What a probe's reflections are looked up as.
enum class ProbeParallax {
    None,  // from the probe's centre, as if everything reflected were far away
    Box,   // projected onto the owner node's extras.probeBox, else onto a box fitted to the walls around the probe
};

struct ProbeOptions {
    uint32_t size = 256;               // texels along a face's side, kMinProbeSize..kMaxProbeSize
    std::vector<std::string> add;      // node names that get a probe whatever their material
    std::vector<std::string> remove;   // node names that never get one
    std::optional<glm::vec3> position; // where every probe sits; none: the centre of its object's bounds
    ProbeParallax parallax = ProbeParallax::Box;
    MipFilter mipFilter = MipFilter::Ggx;  // of the levels rough surfaces read (RenderSettings::environmentFilter's kinds)
    EnvironmentMap environmentMap = EnvironmentMap::Cube;  // as RenderSettings::environmentMap must say when they draw
    ParaboloidCapture paraboloidCapture = ParaboloidCapture::Resample;  // with paraboloid maps; Warp: box-filtered levels
};

constexpr uint32_t kMinProbeSize = 16;
constexpr uint32_t kMaxProbeSize = 2048;
constexpr size_t kMaxProbes = 16;

// Mirror-like (or transmissive): what a material must be, by its factors, to
// get a probe when it does not say (extras.reflective).
constexpr float kMirrorMetallic = 0.9f;
constexpr float kMirrorRoughness = 0.1f;
bool wantsProbe(const Material& material);

struct ProbeSite {
    int instance = -1;  // into Scene::meshInstances; the probe's owner, left out of its captures
    std::string name;   // the owner's node name, for messages
    // World space, with ProbeParallax::Box: the room its reflections are
    // projected onto, fixed at load (rooms do not move); nullopt: none.
    std::optional<Bounds> box;
    // The roughest lobe that reads the probe (base or clear coat, in any
    // material variant): the levels past what it reads are never filtered.
    float roughness = 1.0f;
};

// The mesh instances that get a probe: those with a primitive whose material
// wants one, plus options.add, minus options.remove, in instance order, the
// first kMaxProbes of them (`left` counts the others), each with its box as
// options.parallax asks. Throws Error for a name no mesh node has or a size
// out of range.
std::vector<ProbeSite> chooseProbeSites(const Scene& scene, const ProbeOptions& options, size_t* left = nullptr);

// The centre of an instance's world-space bounds, where its probe sits
// unless ProbeOptions::position says otherwise.
glm::vec3 instanceCentre(const Scene& scene, const MeshInstance& instance);

}  // namespace engine
