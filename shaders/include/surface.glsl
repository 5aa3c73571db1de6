// Material inputs at one fragment: textures, factors, vertex colour, and the
// shading normal in the tangent frame and in world space.
#ifndef SURFACE_GLSL
#define SURFACE_GLSL

#include "draw.glsl"
#include "frame.glsl"
#include "material.glsl"
#include "pipeline_constants.glsl"

struct Surface {
    vec4 baseColor;
    float metallic;
    float roughness;
    float occlusion;
    vec3 emissive;
    vec3 normalTexel;     // the normal map's texel as stored (0..1), or a flat one
    vec3 tangentNormal;   // the shading normal in the tangent frame
    mat3 worldFrame;      // tangent, bitangent, geometric normal in world space, turned to the viewer's side
    vec3 normal;          // the shading normal in world space
    // KHR_materials_clearcoat (clearcoat 0: none; the rest is then unset).
    float clearcoat;
    float clearcoatRoughness;
    vec3 clearcoatNormal;  // in world space
    // KHR_materials_volume: the thickness in world units (0: a thin wall).
    float thickness;
    // KHR_materials_specular and KHR_materials_transmission, textures applied.
    vec3 dielectricF0;
    float specularWeight;
    float transmission;
};

// A normal map's texel as a unit normal in the tangent frame (glTF: +X
// toward +u, +Y toward the image's top), its X and Y scaled by `scale`.
vec3 tangentNormalFromTexel(vec3 texel, float scale) {
    vec3 n = texel * 2.0 - 1.0;
    n.xy *= scale;
    return dot(n, n) > 1e-12 ? normalize(n) : vec3(0.0, 0.0, 1.0);
}

Surface evaluateSurface(vec2 uv0, vec2 uv1, vec4 color, mat3 worldFrame, bool backFace) {
    Surface s;
    s.baseColor = material.baseColorFactor * color;
    if (hasTexture(kTexBaseColor))
        s.baseColor *= texture(baseColorTexture, textureUv(kTexBaseColor, material.baseColorTexCoord, uv0, uv1));

    s.metallic = material.metallic;
    s.roughness = material.roughness;
    s.occlusion = 1.0;
    if (hasTexture(kTexMetallicRoughness)) {
        vec4 mr = texture(metallicRoughnessTexture,
                          textureUv(kTexMetallicRoughness, material.metallicRoughnessTexCoord, uv0, uv1));
        s.roughness *= mr.g;
        s.metallic *= mr.b;
        if (pipelineHas(kLayerOcclusionInMetallicRoughness))
            s.occlusion = 1.0 + material.occlusionStrength * (mr.r - 1.0);
    }
    s.metallic = clamp(s.metallic, 0.0, 1.0);
    s.roughness = clamp(s.roughness, 0.03, 1.0);  // a perfect mirror's highlight has no area

    if (hasTexture(kTexOcclusion)) {
        float ao = texture(occlusionTexture, textureUv(kTexOcclusion, material.occlusionTexCoord, uv0, uv1)).r;
        s.occlusion = 1.0 + material.occlusionStrength * (ao - 1.0);
    }

    s.emissive = material.emissive;
    if (hasTexture(kTexEmissive))
        s.emissive *= texture(emissiveTexture, textureUv(kTexEmissive, material.emissiveTexCoord, uv0, uv1)).rgb;

    // glTF normal maps: +X toward +u, +Y toward the image's top (the
    // bitangent), scaled in X and Y by normalTexture.scale.
    // No normal map reads as the flat stand-in's texel (GpuScene) reads.
    s.normalTexel = vec3(127.0, 127.0, 255.0) / 255.0;
    vec3 n = vec3(0.0, 0.0, 1.0);
    if (frame.normalMaps != 0 && hasTexture(kTexNormal)) {
        s.normalTexel = texture(normalTexture, textureUv(kTexNormal, material.normalTexCoord, uv0, uv1)).xyz;
        n = tangentNormalFromTexel(s.normalTexel, material.normalScale);
    }
    // The back of a double-sided surface is the same surface turned round:
    // its whole frame reverses, which in the front frame's coordinates (those
    // the light and view vectors are carried into) negates the normal.
    if (backFace) n = -n;
    s.tangentNormal = n;
    s.normal = normalize(worldFrame * n);
    s.worldFrame = backFace ? -worldFrame : worldFrame;

    s.clearcoat = pipelineHas(kLayerClearcoat) ? material.clearcoat : 0.0;
    if (s.clearcoat > 0.0) {
        if (hasTexture(kTexClearcoat))
            s.clearcoat *= texture(clearcoatTexture, textureUv(kTexClearcoat, material.clearcoatTexCoord, uv0, uv1)).r;
        s.clearcoatRoughness = material.clearcoatRoughness;
        if (hasTexture(kTexClearcoatRoughness))
            s.clearcoatRoughness *= texture(clearcoatRoughnessTexture, textureUv(kTexClearcoatRoughness,
                                                                                 material.clearcoatRoughnessTexCoord,
                                                                                 uv0, uv1)).g;
        s.clearcoatRoughness = clamp(s.clearcoatRoughness, 0.03, 1.0);
        // The layer has the geometric normal unless it has a normal map of its own.
        vec3 c = vec3(0.0, 0.0, 1.0);
        if (frame.normalMaps != 0 && hasTexture(kTexClearcoatNormal))
            c = tangentNormalFromTexel(texture(clearcoatNormalTexture, textureUv(kTexClearcoatNormal,
                                                                                 material.clearcoatNormalTexCoord,
                                                                                 uv0, uv1)).xyz,
                                       material.clearcoatNormalScale);
        if (backFace) c = -c;
        s.clearcoatNormal = normalize(worldFrame * c);
    }

    s.specularWeight = material.specularWeight;
    s.dielectricF0 = material.dielectricF0;
    if (pipelineHas(kLayerSpecularTextures)) {
        if (hasTexture(kTexSpecular))
            s.specularWeight *=
                texture(specularTexture, textureUv(kTexSpecular, material.specularTexCoord, uv0, uv1)).a;
        if (hasTexture(kTexSpecularColor))
            s.dielectricF0 *= texture(specularColorTexture,
                                      textureUv(kTexSpecularColor, material.specularColorTexCoord, uv0, uv1)).rgb;
    }
    s.dielectricF0 = min(s.dielectricF0, vec3(1.0));
    s.transmission = pipelineHas(kLayerTransmission) ? material.transmission : 0.0;
    if (s.transmission > 0.0 && hasTexture(kTexTransmission))
        s.transmission *= texture(transmissionTexture,
                                  textureUv(kTexTransmission, material.transmissionTexCoord, uv0, uv1)).r;

    s.thickness = 0.0;
    if (s.transmission > 0.0 && material.thickness > 0.0) {
        s.thickness = material.thickness * length(vec3(draw.model[0]));  // the model's scale, taken as uniform
        if (hasTexture(kTexThickness))
            s.thickness *= texture(thicknessTexture, textureUv(kTexThickness, material.thicknessTexCoord, uv0, uv1)).g;
    }
    return s;
}

#endif
