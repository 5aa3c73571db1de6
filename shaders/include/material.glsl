// Per-material data and textures (set 1).
#ifndef MATERIAL_GLSL
#define MATERIAL_GLSL

#include "shader_interface.h"

layout(set = kMaterialSet, binding = kMaterialUniformBinding, std140) uniform MaterialBlock {
    MaterialUniforms material;
};

layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexBaseColor) uniform sampler2D baseColorTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexMetallicRoughness)
    uniform sampler2D metallicRoughnessTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexNormal) uniform sampler2D normalTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexOcclusion) uniform sampler2D occlusionTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexEmissive) uniform sampler2D emissiveTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexClearcoat) uniform sampler2D clearcoatTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexClearcoatRoughness)
    uniform sampler2D clearcoatRoughnessTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexClearcoatNormal)
    uniform sampler2D clearcoatNormalTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexThickness) uniform sampler2D thicknessTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexSpecular) uniform sampler2D specularTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexSpecularColor) uniform sampler2D specularColorTexture;
layout(set = kMaterialSet, binding = kMaterialTextureBinding + kTexTransmission) uniform sampler2D transmissionTexture;

vec2 textureUv(int slot, int set, vec2 uv0, vec2 uv1) {
    vec3 uv = vec3(set == 1 ? uv1 : uv0, 1.0);
    return vec2(dot(material.uvTransform[2 * slot].xyz, uv), dot(material.uvTransform[2 * slot + 1].xyz, uv));
}

#endif
