#include "reflect/scene/probe_sites.h"

#include <algorithm>

#include "reflect/base/error.h"
#include "reflect/scene/probe_box.h"

namespace engine {
namespace {

bool instanceWantsProbe(const Scene& scene, const MeshInstance& instance) {
    for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
        const Material& m = primitive.material >= 0 ? scene.materials[primitive.material] : scene.defaultMaterial;
        if (wantsProbe(m)) return true;
    }
    return false;
}

// Roughness textures only scale their factors down: the factors bound what is read.
float roughestLobe(const Scene& scene, const MeshInstance& instance) {
    float roughest = 0.0f;
    auto take = [&](int index) {
        const Material& m = index >= 0 ? scene.materials[index] : scene.defaultMaterial;
        roughest = std::max(roughest, m.roughnessFactor);
        if (m.clearcoatFactor > 0.0f) roughest = std::max(roughest, m.clearcoatRoughnessFactor);
    };
    for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
        take(primitive.material);
        if (primitive.ownMaterial >= 0) take(primitive.ownMaterial);
        for (const auto& [variant, material] : primitive.variantMaterials) take(material);
    }
    return std::min(roughest, 1.0f);
}

const std::string& nodeName(const Scene& scene, const MeshInstance& instance) {
    static const std::string unnamed;
    return instance.node >= 0 ? scene.nodes[instance.node].name : unnamed;
}

void requireMeshNode(const Scene& scene, const std::string& name, const char* option) {
    for (const MeshInstance& instance : scene.meshInstances)
        if (nodeName(scene, instance) == name) return;
    throw Error(std::string(option) + " " + name + ": the scene has no node of that name with a mesh");
}

}  // namespace

bool wantsProbe(const Material& material) {
    if (material.reflective) return *material.reflective;
    // A transmissive surface shows the live scene behind it through its probe.
    if (material.transmissionFactor > 0.0f) return true;
    // A smooth clear coat is a mirror over whatever is beneath it.
    if (material.clearcoatFactor > 0.0f && material.clearcoatRoughnessFactor <= kMirrorRoughness) return true;
    return material.metallicFactor >= kMirrorMetallic && material.roughnessFactor <= kMirrorRoughness;
}

std::vector<ProbeSite> chooseProbeSites(const Scene& scene, const ProbeOptions& options, size_t* left) {
    if (options.size < kMinProbeSize || options.size > kMaxProbeSize)
        throw Error("probe size " + std::to_string(options.size) + " is outside " + std::to_string(kMinProbeSize) +
                    ".." + std::to_string(kMaxProbeSize));
    for (const std::string& name : options.add) requireMeshNode(scene, name, "--probe");
    for (const std::string& name : options.remove) requireMeshNode(scene, name, "--no-probe");
    auto listed = [](const std::vector<std::string>& names, const std::string& name) {
        return !name.empty() && std::find(names.begin(), names.end(), name) != names.end();
    };

    std::vector<ProbeSite> sites;
    for (size_t i = 0; i < scene.meshInstances.size(); ++i) {
        const MeshInstance& instance = scene.meshInstances[i];
        const std::string& name = nodeName(scene, instance);
        if (listed(options.remove, name)) continue;
        if (listed(options.add, name) || instanceWantsProbe(scene, instance))
            sites.push_back({int(i), name, std::nullopt, roughestLobe(scene, instance)});
    }
    if (left) *left = sites.size() > kMaxProbes ? sites.size() - kMaxProbes : 0;
    if (sites.size() > kMaxProbes) sites.resize(kMaxProbes);
    if (options.parallax == ProbeParallax::Box)
        for (ProbeSite& site : sites) {
            const MeshInstance& owner = scene.meshInstances[site.instance];
            const std::optional<Bounds> authored = owner.node >= 0 ? scene.nodes[owner.node].probeBox : std::nullopt;
            site.box = authored ? authored
                                : fitProbeBox(scene, site.instance, options.position.value_or(instanceCentre(scene, owner)));
        }
    return sites;
}

glm::vec3 instanceCentre(const Scene& scene, const MeshInstance& instance) {
    Bounds local;
    const Mesh& mesh = scene.meshes[instance.mesh];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) local.extend(instance.bounds(mesh, p));
    if (local.empty()) return glm::vec3(instance.world[3]);
    return local.transformed(instance.world).center();
}

}  // namespace engine
