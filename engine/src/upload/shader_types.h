#pragma once
// The shader interface (shaders/include/shader_interface.h) as C++, with
// every field's offset asserted against its std140/std430 place, so that a
// field that C++ would lay out elsewhere than GLSL fails to compile.

#include <cstddef>

#include "reflect/environment/split_sum_table.h"
#include "reflect/scene/probe_sites.h"
#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"
#include "shader_interface.h"

namespace engine::gpu {

// The engine's limits and enumerations are the shaders' constants.
static_assert(engine::kMaxLights == uint32_t(kMaxLights));
static_assert(int(Tonemap::None) == kTonemapNone && int(Tonemap::Neutral) == kTonemapNeutral &&
              int(Tonemap::Aces) == kTonemapAces);
static_assert(int(AlphaMode::Opaque) == kAlphaOpaque && int(AlphaMode::Mask) == kAlphaMask &&
              int(AlphaMode::Blend) == kAlphaBlend);
static_assert(kDebugViewNames.size() == kDebugViewCount && int(DebugView::BaseColor) == kDebugBaseColor &&
              int(DebugView::Normal) == kDebugNormal && int(DebugView::GeometricNormal) == kDebugGeometricNormal &&
              int(DebugView::Tangent) == kDebugTangent && int(DebugView::Bitangent) == kDebugBitangent &&
              int(DebugView::Uv) == kDebugUv && int(DebugView::NormalTexel) == kDebugNormalTexel &&
              int(DebugView::TangentSpaceLight) == kDebugTangentLight && int(DebugView::Diffuse) == kDebugDiffuse &&
              int(DebugView::MetallicRoughness) == kDebugMetallicRoughness &&
              int(DebugView::Occlusion) == kDebugOcclusion && int(DebugView::Emissive) == kDebugEmissive &&
              int(DebugView::Reflection) == kDebugReflection && int(DebugView::Clearcoat) == kDebugClearcoat &&
              int(DebugView::ClearcoatNormal) == kDebugClearcoatNormal &&
              int(DebugView::Transmission) == kDebugTransmission);
constexpr bool debugViewNamesInOrder() {
    for (size_t i = 0; i < kDebugViewNames.size(); ++i)
        if (int(kDebugViewNames[i].view) != int(i)) return false;
    return true;
}
static_assert(debugViewNamesInOrder());

static_assert(offsetof(Light, type) == 12 && offsetof(Light, direction) == 16 && offsetof(Light, range) == 28 &&
              offsetof(Light, radiance) == 32 && offsetof(Light, spotScale) == 44 &&
              offsetof(Light, spotOffset) == 48 && sizeof(Light) == 64);

static_assert(offsetof(FrameUniforms, eye) == 256 && offsetof(FrameUniforms, perspective) == 268 &&
              offsetof(FrameUniforms, forward) == 272 && offsetof(FrameUniforms, exposure) == 284 &&
              offsetof(FrameUniforms, irradianceSH) == 288 && offsetof(FrameUniforms, irradianceScale) == 432 &&
              offsetof(FrameUniforms, lightCount) == 436 && offsetof(FrameUniforms, normalMaps) == 440 &&
              offsetof(FrameUniforms, paraboloidNear) == 444 &&
              offsetof(FrameUniforms, lights) == 464 && offsetof(FrameUniforms, splitSum) == 464 + kMaxLights * 64 &&
              offsetof(FrameUniforms, probeBoxes) == 464 + kMaxLights * 64 + kSplitSumEntries * 16 &&
              offsetof(FrameUniforms, environmentFrame) == 464 + kMaxLights * 64 + kSplitSumEntries * 16 + kMaxProbes * 48 &&
              sizeof(FrameUniforms) == 464 + kMaxLights * 64 + kSplitSumEntries * 16 + kMaxProbes * 48 + 64);
static_assert(int(EnvironmentMap::Cube) == kEnvironmentCube && int(EnvironmentMap::Sphere) == kEnvironmentSphere &&
              int(EnvironmentMap::Paraboloid) == kEnvironmentParaboloid);
static_assert(offsetof(ResampleConstants, kind) == 64 && offsetof(ResampleConstants, sourceLod) == 72 &&
              sizeof(ResampleConstants) == 80);
static_assert(offsetof(ProbeBox, bounded) == 12 && offsetof(ProbeBox, boxMin) == 16 &&
              offsetof(ProbeBox, sharpestLevel) == 28 && offsetof(ProbeBox, boxMax) == 32 && sizeof(ProbeBox) == 48 &&
              size_t(kMaxProbes) == engine::kMaxProbes);
static_assert(kSplitSumSide == int32_t(engine::kSplitSumSize) && kSplitSumEntries == kSplitSumSide * kSplitSumSide);

static_assert(offsetof(MaterialUniforms, emissive) == 16 && offsetof(MaterialUniforms, alphaCutoff) == 28 &&
              offsetof(MaterialUniforms, metallic) == 32 && offsetof(MaterialUniforms, occlusionStrength) == 44 &&
              offsetof(MaterialUniforms, doubleSided) == 52 && offsetof(MaterialUniforms, textureMask) == 56 &&
              offsetof(MaterialUniforms, baseColorTexCoord) == 60 &&
              offsetof(MaterialUniforms, emissiveTexCoord) == 76 && offsetof(MaterialUniforms, dielectricF0) == 80 &&
              offsetof(MaterialUniforms, specularWeight) == 92 && offsetof(MaterialUniforms, transmission) == 96 &&
              offsetof(MaterialUniforms, clearcoat) == 100 && offsetof(MaterialUniforms, clearcoatTexCoord) == 112 &&
              offsetof(MaterialUniforms, thicknessTexCoord) == 124 &&
              offsetof(MaterialUniforms, attenuationPerUnit) == 128 && offsetof(MaterialUniforms, thickness) == 140 &&
              offsetof(MaterialUniforms, uvTransform) == 160 && sizeof(MaterialUniforms) == 160 + 2 * kTextureSlots * 16);

static_assert(offsetof(DrawConstants, normalColumn0) == 64 && offsetof(DrawConstants, determinantSign) == 76 &&
              offsetof(DrawConstants, normalColumn1) == 80 && offsetof(DrawConstants, environmentScale) == 92 &&
              offsetof(DrawConstants, normalColumn2) == 96 && offsetof(DrawConstants, probe) == 108 &&
              sizeof(DrawConstants) == 112);

static_assert(sizeof(PostConstants) == 12);
static_assert(sizeof(FxaaEdgeListHeader) == 16 && offsetof(FxaaEdgeListHeader, count) == 12);
static_assert(offsetof(ProbeFilterConstants, edges) == 32 && sizeof(ProbeFilterConstants) == 128);
static_assert(offsetof(PostConstants, drawnWidth) == 4 && offsetof(PostConstants, drawnHeight) == 8);

}  // namespace engine::gpu
