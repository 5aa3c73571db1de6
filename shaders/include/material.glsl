// Per-material data and textures (descriptor set 1); mirrored by
// engine/src/gpu/gpu_types.h.
#ifndef MATERIAL_GLSL
#define MATERIAL_GLSL

#define ALPHA_OPAQUE 0
#define ALPHA_MASK 1
#define ALPHA_BLEND 2

#define TEX_BASE_COLOR 0
#define TEX_METALLIC_ROUGHNESS 1
#define TEX_NORMAL 2
#define TEX_OCCLUSION 3
#define TEX_EMISSIVE 4

layout(set = 1, binding = 0, std140) uniform MaterialUniforms {
    vec4 baseColorFactor;
    vec4 emissive;       // rgb emissive factor * strength, w alpha cutoff
    vec4 factors;        // metallic, roughness, normal scale, occlusion strength
    ivec4 modes;         // x alpha mode, y double-sided, z bit mask of present textures
    ivec4 texCoords;     // uv set of base colour, metallic-roughness, normal, occlusion
    ivec4 texCoords2;    // x uv set of emissive
    vec4 uvTransform[10]; // rows 0 and 1 of each texture's KHR_texture_transform
} material;

layout(set = 1, binding = 1) uniform sampler2D baseColorTexture;
layout(set = 1, binding = 2) uniform sampler2D metallicRoughnessTexture;
layout(set = 1, binding = 3) uniform sampler2D normalTexture;
layout(set = 1, binding = 4) uniform sampler2D occlusionTexture;
layout(set = 1, binding = 5) uniform sampler2D emissiveTexture;

bool hasTexture(int slot) { return (material.modes.z & (1 << slot)) != 0; }

vec2 textureUv(int slot, int set, vec2 uv0, vec2 uv1) {
    vec3 uv = vec3(set == 1 ? uv1 : uv0, 1.0);
    return vec2(dot(material.uvTransform[2 * slot].xyz, uv), dot(material.uvTransform[2 * slot + 1].xyz, uv));
}

#endif
