#include "noise.h"
#include "procedural_textures.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace scenegen {
namespace {

// Face layout in uv units (one face of a 1 m crate spans the whole texture).
constexpr float kFrameWidth = 0.1f;
constexpr float kFrameRelief = 0.008f;
constexpr float kFrameBevel = 0.015f;
constexpr float kRivetRadius = 0.028f;
constexpr float kRivetRelief = 0.01f;
constexpr float kGrooveHalfWidth = 0.008f;
constexpr float kGrooveDepth = 0.004f;
constexpr std::array<float, 3> kGrooves = {0.3f, 0.5f, 0.7f};  // v of the plank joints

struct CrateSample {
    glm::vec3 albedo;
    float roughness;
    float metallic;
    float occlusion;
    float height;
};

// Distance from uv to the nearest rivet centre; the rivets sit on the middle
// of the frame at the corners and the middle of each side.
float rivetDistance(const glm::vec2& uv) {
    constexpr float a = kFrameWidth * 0.5f;
    constexpr float b = 0.5f;
    constexpr float c = 1.0f - kFrameWidth * 0.5f;
    constexpr std::array<glm::vec2, 8> rivets = {
        glm::vec2(a, a), glm::vec2(b, a), glm::vec2(c, a), glm::vec2(a, b),
        glm::vec2(c, b), glm::vec2(a, c), glm::vec2(b, c), glm::vec2(c, c)};
    float best = 1.0f;
    for (const glm::vec2& r : rivets) {
        best = std::min(best, glm::length(uv - r));
    }
    return best;
}

CrateSample sampleCrate(const glm::vec2& uv) {
    const float edge = std::min(std::min(uv.x, 1.0f - uv.x), std::min(uv.y, 1.0f - uv.y));
    const float scuffs = tiledFbm(uv, 8, 4, 31u);

    if (edge < kFrameWidth) {
        const float rivet = rivetDistance(uv);
        if (rivet < kRivetRadius) {
            const float r = rivet / kRivetRadius;
            return {glm::vec3(0.62f, 0.61f, 0.58f), 0.22f, 1.0f, 1.0f,
                    kFrameRelief + kRivetRelief * std::sqrt(1.0f - r * r)};
        }
        // The frame's inner rim rounds down toward the recessed planks.
        const float toInner = kFrameWidth - edge;
        const float s = std::min(toInner / kFrameBevel, 1.0f);
        const float shoulder = std::sqrt(1.0f - (1.0f - s) * (1.0f - s));
        // Contact shadow right around each rivet.
        const float rivetShadow = 1.0f - 0.35f * (1.0f - glm::smoothstep(kRivetRadius, kRivetRadius * 1.6f, rivet));
        return {glm::vec3(0.42f, 0.42f, 0.43f) * (0.85f + 0.3f * scuffs), 0.26f + 0.2f * scuffs, 1.0f,
                rivetShadow, kFrameRelief * shoulder};
    }

    // Painted planks, recessed behind the frame.
    const float grain = tiledFbm(glm::vec2(uv.x * 0.25f, uv.y * 4.0f), 16, 4, 32u);
    float grooveDistance = 1.0f;
    for (const float g : kGrooves) {
        grooveDistance = std::min(grooveDistance, std::abs(uv.y - g));
    }
    const float plank = std::floor((uv.y - kFrameWidth) / 0.2f);
    const float plankTone = hashUnit(static_cast<int>(plank), 0, 33u);

    const float fromFrame = edge - kFrameWidth;
    float occlusion = glm::mix(0.45f, 1.0f, glm::smoothstep(0.0f, 0.07f, fromFrame));
    occlusion *= glm::mix(0.55f, 1.0f, glm::smoothstep(kGrooveHalfWidth * 0.5f, 0.025f, grooveDistance));

    if (grooveDistance < kGrooveHalfWidth) {
        const float t = grooveDistance / kGrooveHalfWidth;
        return {glm::vec3(0.015f, 0.05f, 0.045f), 0.85f, 0.0f, occlusion, -kGrooveDepth * (1.0f - t * t)};
    }
    glm::vec3 paint = glm::vec3(0.035f, 0.15f, 0.14f) * (0.85f + 0.3f * plankTone);
    paint *= 0.8f + 0.4f * grain;
    return {paint, 0.5f + 0.2f * grain, 0.0f, occlusion, 0.0006f * grain};
}

}  // namespace

CrateTextures makeCrateTextures(int size) {
    CrateTextures t;
    t.baseColor = renderPattern("crate_basecolor.png", size, 3, ColorEncoding::Srgb,
                                [](const glm::vec2& uv) { return glm::vec4(sampleCrate(uv).albedo, 1.0f); });
    t.metalRoughness = renderPattern("crate_metal_roughness.png", size, 3, ColorEncoding::Linear,
                                     [](const glm::vec2& uv) {
                                         const CrateSample s = sampleCrate(uv);
                                         return glm::vec4(0.0f, s.roughness, s.metallic, 1.0f);
                                     });
    t.occlusion = renderPattern("crate_occlusion.png", size, 3, ColorEncoding::Linear, [](const glm::vec2& uv) {
        const float ao = sampleCrate(uv).occlusion;
        return glm::vec4(ao, ao, ao, 1.0f);
    });
    t.normal = renderNormalMap("crate_normal.png", size, [](const glm::vec2& uv) { return sampleCrate(uv).height; });
    return t;
}

}  // namespace scenegen
