// The renderer's material set as the reference reads it: the factors, and
// three of its textures. A texture the material lacks is bound to a
// stand-in (white, or a flat normal); the reference fetches it all the same
// (a naive renderer samples what is bound) and then uses the factor alone.
#ifndef REFERENCE_MATERIAL_GLSL
#define REFERENCE_MATERIAL_GLSL

#include "reference_interface.h"

layout(set = kReferenceMaterialSet, binding = kMaterialUniformBinding, std140) uniform ReferenceMaterialBlock {
    MaterialUniforms material;
};
layout(set = kReferenceMaterialSet, binding = kMaterialTextureBinding + kTexBaseColor) uniform sampler2D baseColorTexture;
layout(set = kReferenceMaterialSet, binding = kMaterialTextureBinding + kTexNormal) uniform sampler2D normalTexture;
layout(set = kReferenceMaterialSet, binding = kMaterialTextureBinding + kTexMetallicRoughness)
    uniform sampler2D metallicRoughnessTexture;

bool present(int slot) { return (material.textureMask & (1 << slot)) != 0; }

vec4 baseColor(vec2 uv) { return texture(baseColorTexture, uv) * material.baseColorFactor; }

#endif
