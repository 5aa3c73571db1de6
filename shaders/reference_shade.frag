#version 460
#extension GL_GOOGLE_include_directive : require
// The naive reference's surface shader, a realistic one of its kind: three
// texture fetches (base colour, tangent-space normal, metallic-roughness as
// gloss and reflectivity), the TBN transform, one Blinn-Phong light, a
// cube-map reflection and Schlick's Fresnel.
#include "reference_material.glsl"

layout(set = kReferenceViewSet, binding = kReferenceViewBinding, std140) uniform ReferenceViewBlock {
    ReferenceUniforms view;
};
layout(set = kReferenceEnvironmentSet, binding = kReferenceEnvironmentBinding) uniform samplerCube environment;

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vTangent;
layout(location = 3) in vec2 vUv;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 T = normalize(vTangent.xyz - N * dot(N, vTangent.xyz));
    vec3 B = cross(N, T) * vTangent.w;
    vec3 normalTexel = texture(normalTexture, vUv).xyz;
    vec3 tangentNormal = present(kTexNormal) ? normalTexel * 2.0 - 1.0 : vec3(0.0, 0.0, 1.0);
    vec3 n = normalize(mat3(T, B, N) * tangentNormal);
    vec4 albedo = baseColor(vUv);
    vec4 metallicRoughness = texture(metallicRoughnessTexture, vUv);  // g: roughness, b: metallic
    float gloss = 1.0 - metallicRoughness.g * material.roughness;
    float reflectivity = metallicRoughness.b * material.metallic;
    vec3 V = normalize(view.eye.xyz - vPosition);
    vec3 L = -view.lightDirection.xyz;
    vec3 H = normalize(L + V);
    float NdL = max(dot(n, L), 0.0);
    float NdH = max(dot(n, H), 0.0);
    float shininess = mix(8.0, 128.0, gloss);
    vec3 diffuse = albedo.rgb * (0.15 + 0.85 * NdL);
    vec3 highlight = vec3(0.5 * gloss * pow(NdH, shininess)) * float(NdL > 0.0);
    vec3 reflected = texture(environment, reflect(-V, n)).rgb * albedo.rgb;
    float F0 = 0.04;
    float fresnel = F0 + (1.0 - F0) * pow(1.0 - max(dot(n, V), 0.0), 5.0);
    outColor = vec4(mix(diffuse, reflected, clamp(fresnel + reflectivity, 0.0, 1.0)) + highlight, albedo.a);
}
