// The interface between the engine and its shaders, compiled as C++ and as
// GLSL: the constants, the descriptor set and binding numbers, and the
// structs the shaders read (uniforms in std140, push constants in std430).
// Each group of 16 bytes is a vec4, a mat4's column, a vec3 and a 4-byte
// scalar, or four 4-byte scalars, so that C++ lays every field out where
// GLSL does; engine/src/upload/shader_types.h asserts each offset.
#ifndef SHADER_INTERFACE_H
#define SHADER_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>

#include <glm/glm.hpp>

namespace engine::gpu {
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = uint32_t;
#define SHADER_CONSTANT(name, value) constexpr int32_t name = value
#else
#define SHADER_CONSTANT(name, value) const int name = value
#endif

// Descriptor sets and their bindings.
SHADER_CONSTANT(kFrameSet, 0);  // FrameUniforms, one per pass, chosen by a dynamic offset
SHADER_CONSTANT(kFrameBinding, 0);
SHADER_CONSTANT(kMaterialSet, 1);
SHADER_CONSTANT(kMaterialUniformBinding, 0);  // MaterialUniforms
SHADER_CONSTANT(kMaterialTextureBinding, 1);  // the first of kTextureSlots consecutive samplers
SHADER_CONSTANT(kEnvironmentSet, 2);          // the one environment a draw reflects
SHADER_CONSTANT(kEnvironmentBinding, 0);      // its cube map
SHADER_CONSTANT(kEnvironmentAtlasBinding, 1);  // its sphere or dual-paraboloid map (a cube's faces where it has none)
SHADER_CONSTANT(kDeformSet, 3);  // where vertex shaders deform: deform_interface.h's buffers

// Punctual lights shaded per pass; a scene's further lights are ignored.
SHADER_CONSTANT(kMaxLights, 8);
SHADER_CONSTANT(kSplitSumSide, 16);  // engine::kSplitSumSize
SHADER_CONSTANT(kSplitSumEntries, 256);
SHADER_CONSTANT(kMaxProbes, 16);  // engine::kMaxProbes
SHADER_CONSTANT(kLightDirectional, 0);
SHADER_CONSTANT(kLightPoint, 1);
SHADER_CONSTANT(kLightSpot, 2);

// Display transforms (engine::Tonemap), and the capture mode of probe
// faces: scene-linear radiance, unclamped, for an HDR target.
SHADER_CONSTANT(kTonemapNone, 0);
SHADER_CONSTANT(kTonemapNeutral, 1);
SHADER_CONSTANT(kTonemapAces, 2);
SHADER_CONSTANT(kTonemapCapture, 3);

// Views of one shading input at a time (engine::DebugView).
SHADER_CONSTANT(kDebugNone, 0);
SHADER_CONSTANT(kDebugBaseColor, 1);
SHADER_CONSTANT(kDebugNormal, 2);           // the shading (normal-mapped) normal, world space
SHADER_CONSTANT(kDebugGeometricNormal, 3);  // the interpolated vertex normal, world space
SHADER_CONSTANT(kDebugTangent, 4);          // world space
SHADER_CONSTANT(kDebugBitangent, 5);        // world space, w * cross(normal, tangent)
SHADER_CONSTANT(kDebugUv, 6);               // fract(uv0) in red and green
SHADER_CONSTANT(kDebugNormalTexel, 7);      // the normal map's texel as stored
SHADER_CONSTANT(kDebugTangentLight, 8);     // the first light's direction in the tangent frame
SHADER_CONSTANT(kDebugDiffuse, 9);          // the Lambert term of the punctual lights alone
SHADER_CONSTANT(kDebugMetallicRoughness, 10);
SHADER_CONSTANT(kDebugOcclusion, 11);
SHADER_CONSTANT(kDebugEmissive, 12);
SHADER_CONSTANT(kDebugReflection, 13);  // the reflected environment (a probe's or the static one) alone
SHADER_CONSTANT(kDebugClearcoat, 14);        // R: KHR_materials_clearcoat's factor, G: its roughness
SHADER_CONSTANT(kDebugClearcoatNormal, 15);  // world space; the geometric normal where there is no coat
SHADER_CONSTANT(kDebugTransmission, 16);     // R: transmission, G: volume thickness (world units, at most 1)
SHADER_CONSTANT(kDebugViewCount, 17);

// glTF alpha modes (engine::AlphaMode).
SHADER_CONSTANT(kAlphaOpaque, 0);
SHADER_CONSTANT(kAlphaMask, 1);
SHADER_CONSTANT(kAlphaBlend, 2);

// Specialization constants of the scene pipelines: what would otherwise be
// a branch in every fragment is decided when the pipeline is made.
SHADER_CONSTANT(kSpecAlphaMode, 0);  // kAlpha*: opaque (no discard), mask or blend
SHADER_CONSTANT(kSpecDebugView, 1);  // kDebug*
SHADER_CONSTANT(kSpecTonemap, 2);    // kTonemap*
SHADER_CONSTANT(kSpecLayers, 3);     // kLayer* bits: the costlier features the draw's material uses
SHADER_CONSTANT(kSpecEnvironmentMap, 4);  // kEnvironment*: how environments are stored and read
SHADER_CONSTANT(kSpecTextures, 5);        // bit kTex* set: the draw's material samples that texture
SHADER_CONSTANT(kSpecUnlit, 6);           // 1: the draw's material is KHR_materials_unlit
SHADER_CONSTANT(kSpecReflectsProbe, 7);   // 1: the draw reflects a live probe (its owner, in the main pass)
SHADER_CONSTANT(kSpecHemisphere, 8);      // background.frag, 1: it fills a paraboloid hemisphere

// How an environment is stored (engine::EnvironmentMap): a cube map; a
// sphere map (one layer, centred on the main camera's view axis); a dual
// paraboloid map (layer 0 the +Z hemisphere, layer 1 the -Z one).
SHADER_CONSTANT(kEnvironmentCube, 0);
SHADER_CONSTANT(kEnvironmentSphere, 1);
SHADER_CONSTANT(kEnvironmentParaboloid, 2);

// Material features compiled only into the pipelines of the materials that
// have them (lavapipe runs both sides of a branch).
SHADER_CONSTANT(kLayerClearcoat, 1);         // KHR_materials_clearcoat
SHADER_CONSTANT(kLayerTransmission, 2);      // KHR_materials_transmission (and _volume)
SHADER_CONSTANT(kLayerSpecularTextures, 4);  // KHR_materials_specular's textures
SHADER_CONSTANT(kLayerOcclusionInMetallicRoughness, 8);  // the occlusion is the metallic-roughness texel's R

// A material's texture slots, in binding order from kMaterialTextureBinding.
SHADER_CONSTANT(kTexBaseColor, 0);
SHADER_CONSTANT(kTexMetallicRoughness, 1);
SHADER_CONSTANT(kTexNormal, 2);
SHADER_CONSTANT(kTexOcclusion, 3);
SHADER_CONSTANT(kTexEmissive, 4);
SHADER_CONSTANT(kTexClearcoat, 5);
SHADER_CONSTANT(kTexClearcoatRoughness, 6);
SHADER_CONSTANT(kTexClearcoatNormal, 7);
SHADER_CONSTANT(kTexThickness, 8);
SHADER_CONSTANT(kTexSpecular, 9);
SHADER_CONSTANT(kTexSpecularColor, 10);
SHADER_CONSTANT(kTexTransmission, 11);
SHADER_CONSTANT(kTextureSlots, 12);

struct Light {
    vec3 position;
    int type;  // kLight*
    vec3 direction;  // the direction the light travels (unit)
    float range;     // 0: infinite
    vec3 radiance;   // colour * intensity
    // KHR_lights_punctual's smooth cone: clamp(cos(angle) * scale + offset, 0, 1).
    float spotScale;
    float spotOffset;
    float padding0, padding1, padding2;
};

// Where a probe captured from and the room its reflections are projected
// onto (engine/include/reflect/scene/probe_box.h), in world space.
struct ProbeBox {
    vec3 centre;
    int bounded;  // 0: no box, reflections are looked up along their own direction
    vec3 boxMin;
    float sharpestLevel;  // the sharpest level reflections read: above 0 while a face holds a coarse capture
    vec3 boxMax;
    float padding1;
};

struct FrameUniforms {
    mat4 view;
    mat4 projection;
    mat4 viewProjection;
    mat4 inverseViewProjection;
    vec3 eye;
    int perspective;  // 0: orthographic, looking along `forward`
    vec3 forward;
    float exposure;        // the multiplier on radiance (2^EV; 1 in probe captures)
    vec4 irradianceSH[9];  // rgb: L2 spherical harmonics of the environment's irradiance / pi
    float irradianceScale;  // 0: the environment is off
    int lightCount;
    int normalMaps;  // 0: normal textures are ignored
    // Above 0: a probe capture into one paraboloid hemisphere, looking along
    // +Z of `view` (shaders/include/paraboloid_warp.glsl), with this near
    // distance; `projection` is unused.
    float paraboloidNear;
    int padding1, padding2, padding3, padding4;
    Light lights[kMaxLights];
    // The split-sum table (engine/include/reflect/environment/split_sum_table.h),
    // 16 x 16 (A, B) pairs in xy (zw unused: a lookup reads each entry
    // whole): rows of n.v, roughness down.
    vec4 splitSum[kSplitSumEntries];
    ProbeBox probeBoxes[kMaxProbes];  // the main pass's probes (captures draw with none)
    // World to the frame sphere and paraboloid maps are stored in: the main
    // camera's view rotation for sphere maps, the identity for paraboloids.
    mat4 environmentFrame;
};

struct MaterialUniforms {
    vec4 baseColorFactor;
    vec3 emissive;  // factor * KHR_materials_emissive_strength
    float alphaCutoff;
    float metallic;
    float roughness;
    float normalScale;
    float occlusionStrength;
    int unlit;  // KHR_materials_unlit: the base colour is the colour
    int doubleSided;
    int textureMask;  // bit kTex* set: that texture is present
    int baseColorTexCoord;
    int metallicRoughnessTexCoord;
    int normalTexCoord;
    int occlusionTexCoord;
    int emissiveTexCoord;
    // A dielectric's Fresnel at normal incidence, from KHR_materials_ior and
    // KHR_materials_specular's colour factor (not yet clamped to 1: its
    // texture multiplies first), and the weight of its specular lobe
    // (KHR_materials_specular's factor).
    vec3 dielectricF0;
    float specularWeight;
    // KHR_materials_transmission: the part of the dielectric's diffuse lobe
    // that lets through what is behind (a thin wall: straight through).
    float transmission;
    // KHR_materials_clearcoat: the layer's weight, roughness and normal
    // texture scale, and its textures' sets.
    float clearcoat;
    float clearcoatRoughness;
    float clearcoatNormalScale;
    int clearcoatTexCoord;
    int clearcoatRoughnessTexCoord;
    int clearcoatNormalTexCoord;
    // KHR_materials_volume: the thickness (world units: the model's scale is
    // applied) and what is left of each channel per world unit travelled
    // (attenuationColor ^ (1 / attenuationDistance)); thickness 0: a thin wall.
    int thicknessTexCoord;
    vec3 attenuationPerUnit;
    float thickness;
    float ior;  // KHR_materials_ior, for the refraction of a volume (0: infinite)
    // The sets of KHR_materials_specular's and KHR_materials_transmission's textures.
    int specularTexCoord;
    int specularColorTexCoord;
    int transmissionTexCoord;
    // Rows 0 and 1 of each slot's KHR_texture_transform, slot by slot.
    vec4 uvTransform[2 * kTextureSlots];
};

struct DrawConstants {
    mat4 model;
    // The inverse transpose of the model matrix's upper 3x3, by columns.
    vec3 normalColumn0;
    float determinantSign;  // of the model matrix: -1 mirrors
    vec3 normalColumn1;
    // The factor on the bound environment map's radiance: the sky's
    // intensity for the static environment, 1 for a probe's capture.
    float environmentScale;
    vec3 normalColumn2;
    int probe;  // the probe whose capture is bound, into FrameUniforms::probeBoxes; -1: the static environment
};

// The post pass (FXAA's fxaa_edges.comp and fxaa_filter.comp,
// downsample.frag): the main pass's image, bound twice, and what the pass is
// asked to do; FXAA's passes also bind the colour image and its edge list.
SHADER_CONSTANT(kPostSet, 0);
SHADER_CONSTANT(kPostEncodedBinding, 0);  // as stored: sRGB-encoded values (a UNORM view)
SHADER_CONSTANT(kPostLinearBinding, 1);   // decoded to linear light by the sampler (the sRGB view)
SHADER_CONSTANT(kPostOutputBinding, 2);   // FXAA: the colour image's UNORM view, stored into
SHADER_CONSTANT(kPostEdgesBinding, 3);    // FXAA: the edge list, a storage buffer

// FXAA's edge list (fxaa_edge_list.glsl): this header, then each edge
// pixel's x | y << 16. fxaa_edges.comp reads the pixels of a block
// kFxaaBlockSide square per invocation; each of the filter's workgroups
// filters kFxaaFilterGroupSize edge pixels, in rows of kFxaaFilterMaxGroups
// workgroups (Vulkan's least maxComputeWorkGroupCount) or fewer.
SHADER_CONSTANT(kFxaaBlockSide, 4);
SHADER_CONSTANT(kFxaaFilterGroupSize, 64);
SHADER_CONSTANT(kFxaaFilterMaxGroups, 65535);

struct FxaaEdgeListHeader {
    uint groupsX, groupsY, groupsZ;  // the filter's dispatch, a VkDispatchIndirectCommand
    uint count;                      // of edge pixels
};

struct PostConstants {
    int supersampling;  // downsample.frag: scene texels along each side of an output pixel
    int drawnWidth;     // upscale.comp: the corner of the scene image the main pass drew
    int drawnHeight;
};

// The post pass's upscale (upscale.comp), a compute pass: the scene image's
// stored values in, the colour image's out (both UNORM views).
SHADER_CONSTANT(kUpscaleSet, 0);
SHADER_CONSTANT(kUpscaleSceneBinding, 0);
SHADER_CONSTANT(kUpscaleOutputBinding, 1);

// The compute passes that write an image level by level from a cube map
// (probe_filter.comp, environment_resample.comp): one dispatch per level.
SHADER_CONSTANT(kLevelSourceBinding, 0);  // the cube, sampled
SHADER_CONSTANT(kLevelTargetBinding, 1);  // the level written, as a 2D array of the image's layers

// A cube resampled into a sphere or dual-paraboloid map.
struct ResampleConstants {
    mat4 environmentFrame;  // FrameUniforms::environmentFrame
    int kind;               // kEnvironmentSphere or kEnvironmentParaboloid
    int size;               // the level's texels along a side
    float sourceLod;        // the cube's level whose texels are as large
    int padding0;
};

// A probe's GGX prefilter of its box-filtered cube.
struct ProbeFilterConstants {
    int level;        // the level written
    int size;         // its texels along a side
    int sourceSize;   // level 0's
    float roughness;  // the level's (engine/include/reflect/environment/cube_filter.h); 0: copied from the box chain
    int samples;      // per texel (engine::prefilterSamples)
    int padding0, padding1, padding2;
    // Face f's texels written: those within edges[4 f] of its x = 0 side,
    // edges[4 f + 1] of its x = size - 1 side, and edges[4 f + 2], [4 f + 3]
    // of its y sides (size: the whole face, 0: none); the others keep what
    // they hold, since nothing they read changed.
    int edges[24];
};

#undef SHADER_CONSTANT
#ifdef __cplusplus
}  // namespace engine::gpu
#endif

#endif
