#pragma once
// What a user can change about how a frame is drawn.

#include <glm/glm.hpp>

namespace engine {

enum class Tonemap { None = 0, Neutral = 1, Aces = 2 };

// Keep in step with shaders/include/debug_views.glsl.
enum class DebugView {
    None = 0,
    BaseColor,
    Normal,             // the shading (normal-mapped) normal, world space
    GeometricNormal,    // the interpolated vertex normal, world space
    Tangent,            // world space
    Bitangent,          // world space, w * cross(normal, tangent)
    Uv,                 // fract(uv0) in red and green
    NormalTexel,        // the normal map's texel as stored
    TangentSpaceLight,  // the first light's direction in the tangent frame
    Diffuse,            // the Lambert term of the punctual lights alone
    MetallicRoughness,
    Occlusion,
    Emissive,
    Reflection,         // the reflected environment (a probe's or the static one) alone
};

// The environment until panoramas arrive: a vertical gradient, in linear
// radiance, that is both the background and the ambient light.
struct SkyGradient {
    glm::vec3 zenith{0.16f, 0.30f, 0.62f};
    glm::vec3 horizon{0.62f, 0.68f, 0.76f};
    glm::vec3 ground{0.16f, 0.15f, 0.14f};
    float intensity = 1.0f;

    bool operator==(const SkyGradient&) const = default;
};

struct RenderSettings {
    Tonemap tonemap = Tonemap::Neutral;
    float exposure = 0.0f;  // in stops (EV): radiance is scaled by 2^exposure
    DebugView debugView = DebugView::None;
    bool normalMaps = true;
    bool reflections = true;  // live probes; off: every surface reflects the static environment
    bool environment = true;  // off: a black background and no environment light
    SkyGradient sky;
};

}  // namespace engine
