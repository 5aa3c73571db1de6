#pragma once
// What a user can change about how a frame is drawn.

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "reflect/scene/probe_schedule.h"

namespace engine {

// Punctual lights shaded per frame; a scene's further lights are ignored.
inline constexpr uint32_t kMaxLights = 8;

enum class Tonemap { None = 0, Neutral = 1, Aces = 2 };

// How the static environment's mip levels are made (environment/cube_filter.h).
enum class MipFilter { Box, Ggx };

// How environments (the static one and live probes) are stored and read:
// as cube maps, or resampled from them into sphere maps (one image, centred
// on the main camera's view axis, singular behind what it reflects) or dual
// paraboloid maps (one image per hemisphere).
enum class EnvironmentMap { Cube = 0, Sphere = 1, Paraboloid = 2 };

// How a live probe's paraboloid maps are drawn: from its cube's six faces,
// resampled; or directly, in a pass per hemisphere that moves each vertex
// to where its direction lies in the map (a third of the passes, but edges
// stay straight where the map bends them: right for small triangles only).
enum class ParaboloidCapture { Resample, Warp };

// Views of one shading input at a time; the shaders know each by its value
// (kDebug* in shaders/include/shader_interface.h, asserted to match).
enum class DebugView {
    None = 0,
    BaseColor,
    Normal,
    GeometricNormal,
    Tangent,
    Bitangent,
    Uv,
    NormalTexel,
    TangentSpaceLight,
    Diffuse,
    MetallicRoughness,
    Occlusion,
    Emissive,
    Reflection,
    Clearcoat,
    ClearcoatNormal,
    Transmission,
};

// Every debug view in value order, with the name the tools know it by and
// what it shows where the name alone does not say.
struct DebugViewName {
    DebugView view;
    const char* name;
    const char* shows;
};
inline constexpr std::array<DebugViewName, 17> kDebugViewNames = {{
    {DebugView::None, "none", ""},
    {DebugView::BaseColor, "basecolor", ""},
    {DebugView::Normal, "normal", "shading normal"},
    {DebugView::GeometricNormal, "geometric-normal", ""},
    {DebugView::Tangent, "tangent", ""},
    {DebugView::Bitangent, "bitangent", ""},
    {DebugView::Uv, "uv", ""},
    {DebugView::NormalTexel, "normal-texel", ""},
    {DebugView::TangentSpaceLight, "tangent-light", "the first light in the tangent frame"},
    {DebugView::Diffuse, "diffuse", "Lambert term of the lights"},
    {DebugView::MetallicRoughness, "metallic-roughness", ""},
    {DebugView::Occlusion, "occlusion", ""},
    {DebugView::Emissive, "emissive", ""},
    {DebugView::Reflection, "reflection", "what each surface reflects, alone"},
    {DebugView::Clearcoat, "clearcoat", "R: the clear coat, G: its roughness"},
    {DebugView::ClearcoatNormal, "clearcoat-normal", "the clear coat's normal"},
    {DebugView::Transmission, "transmission", "R: transmission, G: volume thickness in world units, at most 1"},
}};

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
    // Whether the main pass draws probe owners through pipelines of their
    // own, the only ones that read a probe's box (the other draws are some
    // 5% cheaper on lavapipe), or through their materials' pipelines, which
    // then all read it: one pipeline fewer to compile (150-250 ms on a fresh
    // machine) where the probes' cubes are alike in shape to the static
    // environment's (sides powers of two), the better choice for a single
    // frame.
    bool probeOwnerPipelines = true;
    bool environment = true;  // off: a black background and no environment light
    SkyGradient sky;
    MipFilter environmentFilter = MipFilter::Ggx;
    // Live probes must store theirs the same way (ProbeOptions::environmentMap).
    EnvironmentMap environmentMap = EnvironmentMap::Cube;
    // Which probe faces a frame captures again (ProbeSchedule): `Always` makes
    // every frame exact on its own; `OnChange` captures a face only when
    // what it sees changed, at most probeFacesPerFrame of them (0: all).
    ProbeUpdate probeUpdate = ProbeUpdate::Always;
    uint32_t probeFacesPerFrame = 0;
    // Cube map probes capture the faces they take this frame at size >> L
    // into level L of their cubes (coarse; L is this, at most the probes'
    // EnvironmentProbe::coarsestCaptureLevel), and surfaces read them no
    // sharper than their coarsest face's level until every face is captured
    // at full size again (ProbeSchedule::coarsestLevel): the viewer's, while
    // its main pass draws at a reduced scale. Not under `Once`.
    uint32_t probeCaptureLevel = 0;
    // The main pass's resolution, as a fraction of the target's (0.25 to 1;
    // kept within those). Below 1 only where the target has an FXAA post
    // pass: the main pass then draws a corner of the scene image, and the
    // post pass upscales it (Catmull-Rom) instead of FXAA.
    float resolutionScale = 1.0f;
    // Where primitives have levels of detail (addLevelsOfDetail), a pass
    // draws the coarsest whose error, projected into it, is at most this
    // many of its pixels; 0: always the full triangle lists. Probe faces
    // apply it only when captured coarse (probeCaptureLevel above 0), so
    // that a full-size capture is always exact: the viewer's, while its main
    // pass draws at a reduced scale.
    float levelOfDetailPixels = 0.0f;
};

}  // namespace engine
