#pragma once
// A posed Scene as Embree sees it: every primitive of every mesh instance
// as one triangle geometry in world space, its vertices carried there as the
// mesh vertex shader carries them (skins and morph targets applied on the
// CPU with the deformation shader's formulas, shaders/include/deform.glsl),
// and its material as the mesh shaders read it. Hits on the back of a
// single-sided surface are ignored, as the raster path culls them, and so
// are masked texels below their cutoff.

#include <cstdint>
#include <memory>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "reflect/scene/scene.h"
#include "upload/shader_types.h"

namespace engine::trace {

struct TracedPrimitive {
    std::vector<Vertex> vertices;   // world space; tangent.w: the handedness, mirroring included
    std::vector<uint32_t> indices;  // three per triangle, into vertices
    const Material* material = nullptr;
    gpu::MaterialUniforms uniforms{};
    float determinantSign = 1.0f;  // of the model matrix: -1 turns the winding round
    float modelScale = 1.0f;       // the length of the model matrix's first column (volume thickness)
};

// Interpolated attributes at a hit.
struct HitPoint {
    const TracedPrimitive* primitive = nullptr;
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // interpolated vertex normal, unit
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
    glm::vec2 uv0{0.0f}, uv1{0.0f};
    glm::vec4 color{1.0f};
    glm::vec3 faceNormal{0.0f, 0.0f, 1.0f};  // unit, on the front side
    bool frontFacing = true;
    float distance = 0.0f;
};

// Which hits a ray accepts (TracedScene::intersect).
struct TraceContext {
    RTCIntersectContext embree;  // first: Embree hands the filter this
    const Scene* scene = nullptr;
    bool backFaces = false;  // also the back of single-sided surfaces (a ray inside a volume)
};

class TracedScene {
public:
    explicit TracedScene(const Scene& scene);
    ~TracedScene();
    TracedScene(const TracedScene&) = delete;
    TracedScene& operator=(const TracedScene&) = delete;

    // The nearest accepted hit along origin + t * direction, t in (tnear, inf).
    bool intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, bool backFaces,
                   HitPoint& hit) const;

    const Scene& scene() const { return scene_; }

private:
    const Scene& scene_;
    struct ReleaseDevice {
        void operator()(RTCDevice device) const { rtcReleaseDevice(device); }
    };
    struct ReleaseScene {
        void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
    };
    std::vector<TracedPrimitive> primitives_;  // by Embree geometry id
    std::unique_ptr<RTCDeviceTy, ReleaseDevice> device_;
    std::unique_ptr<RTCSceneTy, ReleaseScene> embreeScene_;  // released before the device
};

// The base colour's alpha at a point of a primitive (factor, texture, vertex colour).
float baseAlpha(const Scene& scene, const TracedPrimitive& primitive, glm::vec2 uv0, glm::vec2 uv1, float colorAlpha);

}  // namespace engine::trace
