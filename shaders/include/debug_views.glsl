// Views of one material input at a time, written straight to the output.
#ifndef DEBUG_VIEWS_GLSL
#define DEBUG_VIEWS_GLSL

#define DEBUG_BASE_COLOR 1
#define DEBUG_NORMAL 2
#define DEBUG_GEOMETRIC_NORMAL 3
#define DEBUG_METALLIC_ROUGHNESS 4
#define DEBUG_OCCLUSION 5
#define DEBUG_EMISSIVE 6
#define DEBUG_UV 7

// Values go to an sRGB attachment: data views are pre-linearised so that the
// stored byte is the value itself (0.5 stays 128).
vec3 asStoredValue(vec3 v) { return pow(clamp(v, 0.0, 1.0), vec3(2.2)); }

vec3 debugColor(int view, Surface s, vec2 uv) {
    if (view == DEBUG_BASE_COLOR) return s.baseColor.rgb;
    if (view == DEBUG_NORMAL) return asStoredValue(s.normal * 0.5 + 0.5);
    if (view == DEBUG_GEOMETRIC_NORMAL) return asStoredValue(s.geometricNormal * 0.5 + 0.5);
    if (view == DEBUG_METALLIC_ROUGHNESS) return asStoredValue(vec3(0.0, s.roughness, s.metallic));
    if (view == DEBUG_OCCLUSION) return asStoredValue(vec3(s.occlusion));
    if (view == DEBUG_EMISSIVE) return s.emissive;
    if (view == DEBUG_UV) return asStoredValue(vec3(fract(uv), 0.0));
    return vec3(1.0, 0.0, 1.0);
}

#endif
