// Views of one shading input at a time, written straight to the output.
#ifndef DEBUG_VIEWS_GLSL
#define DEBUG_VIEWS_GLSL

#include "shader_interface.h"
#include "surface.glsl"

// Values go to an sRGB attachment: data views are pre-linearised so that the
// stored byte is the value itself (0.5 is stored as 128).
vec3 asStoredValue(vec3 v) {
    v = clamp(v, 0.0, 1.0);
    return mix(v / 12.92, pow((v + 0.055) / 1.055, vec3(2.4)), greaterThan(v, vec3(0.04045)));
}

// Unit vectors as colours: (x, y, z) * 0.5 + 0.5.
vec3 asDirection(vec3 d) { return asStoredValue(d * 0.5 + 0.5); }

vec3 debugColor(int view, Surface s, vec2 uv, vec3 tangentLight, vec3 diffuse) {
    if (view == kDebugBaseColor) return s.baseColor.rgb;
    if (view == kDebugNormal) return asDirection(s.normal);
    if (view == kDebugGeometricNormal) return asDirection(s.worldFrame[2]);
    if (view == kDebugTangent) return asDirection(s.worldFrame[0]);
    if (view == kDebugBitangent) return asDirection(s.worldFrame[1]);
    if (view == kDebugUv) return asStoredValue(vec3(fract(uv), 0.0));
    if (view == kDebugNormalTexel) return asStoredValue(s.normalTexel);
    if (view == kDebugTangentLight) return asDirection(tangentLight);
    if (view == kDebugDiffuse) return diffuse;
    if (view == kDebugMetallicRoughness) return asStoredValue(vec3(0.0, s.roughness, s.metallic));
    if (view == kDebugOcclusion) return asStoredValue(vec3(s.occlusion));
    if (view == kDebugEmissive) return s.emissive;
    if (view == kDebugClearcoat)
        return asStoredValue(s.clearcoat > 0.0 ? vec3(s.clearcoat, s.clearcoatRoughness, 0.0) : vec3(0.0));
    if (view == kDebugClearcoatNormal) return asDirection(s.clearcoat > 0.0 ? s.clearcoatNormal : s.worldFrame[2]);
    if (view == kDebugTransmission) return asStoredValue(vec3(s.transmission, min(s.thickness, 1.0), 0.0));
    return vec3(1.0, 0.0, 1.0);
}

#endif
