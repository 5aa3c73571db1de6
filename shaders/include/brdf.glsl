// The glTF 2.0 metallic-roughness BRDF (the specification's Appendix B):
// GGX distribution, height-correlated Smith visibility, Schlick Fresnel,
// Lambertian diffuse.
#ifndef BRDF_GLSL
#define BRDF_GLSL

#include "frame.glsl"

const float PI = 3.14159265358979;

float distributionGgx(float nDotH, float alpha) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float visibilitySmithGgx(float nDotL, float nDotV, float alpha) {
    float a2 = alpha * alpha;
    float v = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
    float l = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
    float sum = v + l;
    return sum > 0.0 ? 0.5 / sum : 0.0;
}

vec3 fresnelSchlick(vec3 f0, float vDotH) {
    float x = clamp(1.0 - vDotH, 0.0, 1.0);
    float x2 = x * x;
    return f0 + (1.0 - f0) * (x2 * x2 * x);  // pow() is exp2(log2()) on a CPU rasteriser
}

float maxComponent(vec3 v) { return max(v.x, max(v.y, v.z)); }

// The glTF material as a mix of a metal and a dielectric by metallic; the
// dielectric's specular lobe has Fresnel f0 dielectricF0 (0.04, or from
// KHR_materials_ior and KHR_materials_specular's colour) and weight
// specularWeight (KHR_materials_specular), and its diffuse lobe gets what that
// lobe does not reflect, less what KHR_materials_transmission lets through
// (which only the environment light, from behind, supplies).
struct SurfacePoint {
    vec3 diffuseColor;  // base colour * (1 - metallic)
    vec3 f0;            // mix(dielectricF0 * specularWeight, base colour, metallic), for image-based light
    vec3 baseColor;
    float metallic;
    vec3 dielectricF0;
    float specularWeight;
    float alpha;        // roughness squared
    float roughness;
};

// Outgoing radiance toward v for light of radiance `radiance` arriving along l.
vec3 shadePunctual(SurfacePoint s, vec3 n, vec3 v, vec3 l, vec3 radiance) {
    float nDotL = dot(n, l);
    if (nDotL <= 0.0) return vec3(0.0);
    float nDotV = max(dot(n, v), 1e-4);
    vec3 h = normalize(l + v);
    float nDotH = max(dot(n, h), 0.0);
    float vDotH = max(dot(v, h), 0.0);
    vec3 dielectric = s.specularWeight * fresnelSchlick(s.dielectricF0, vDotH);
    vec3 metal = fresnelSchlick(s.baseColor, vDotH);
    vec3 diffuse = (1.0 - maxComponent(dielectric)) * s.diffuseColor / PI;
    vec3 specular = mix(dielectric, metal, s.metallic) * distributionGgx(nDotH, s.alpha) *
                    visibilitySmithGgx(nDotL, nDotV, s.alpha);
    return (diffuse + specular) * radiance * nDotL;
}

// KHR_materials_clearcoat's layer for light of radiance `radiance` arriving
// along l: a GGX lobe of f0 0.04 (ior 1.5), f90 1, about the layer's normal n.
vec3 shadeClearcoat(vec3 n, vec3 v, vec3 l, float alpha, vec3 radiance) {
    float nDotL = dot(n, l);
    if (nDotL <= 0.0) return vec3(0.0);
    vec3 h = normalize(l + v);
    float f = fresnelSchlick(vec3(0.04), max(dot(v, h), 0.0)).x;
    return f * distributionGgx(max(dot(n, h), 0.0), alpha) * visibilitySmithGgx(nDotL, max(dot(n, v), 1e-4), alpha) *
           radiance * nDotL;
}

// The split-sum approximation's scale and bias on f0 for image-based
// specular light: bilinear between the texel centres of the frame's table,
// as engine::splitSumLookup reads it.
vec2 splitSumEntry(int column, int row) { return frame.splitSum[row * kSplitSumSide + column].xy; }
vec2 environmentBrdf(float nDotV, float roughness) {
    float last = float(kSplitSumSide - 1);
    vec2 p = clamp(vec2(nDotV, roughness) * float(kSplitSumSide) - 0.5, vec2(0.0), vec2(last));
    ivec2 i0 = ivec2(p);
    ivec2 i1 = min(i0 + 1, ivec2(kSplitSumSide - 1));
    vec2 f = p - vec2(i0);
    vec2 top = mix(splitSumEntry(i0.x, i0.y), splitSumEntry(i1.x, i0.y), f.x);
    vec2 bottom = mix(splitSumEntry(i0.x, i1.y), splitSumEntry(i1.x, i1.y), f.x);
    return mix(top, bottom, f.y);
}
#endif
