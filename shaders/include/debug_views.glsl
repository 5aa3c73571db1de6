// Views of one shading input at a time, written straight to the output.
// Keep in step with engine::DebugView.
#ifndef DEBUG_VIEWS_GLSL
#define DEBUG_VIEWS_GLSL

#define DEBUG_BASE_COLOR 1
#define DEBUG_NORMAL 2
#define DEBUG_GEOMETRIC_NORMAL 3
#define DEBUG_TANGENT 4
#define DEBUG_BITANGENT 5
#define DEBUG_UV 6
#define DEBUG_NORMAL_TEXEL 7
#define DEBUG_TANGENT_LIGHT 8
#define DEBUG_DIFFUSE 9
#define DEBUG_METALLIC_ROUGHNESS 10
#define DEBUG_OCCLUSION 11
#define DEBUG_EMISSIVE 12
#define DEBUG_REFLECTION 13  // what the surface reflects along R, alone (mesh.frag)

// Values go to an sRGB attachment: data views are pre-linearised so that the
// stored byte is the value itself (0.5 is stored as 128).
vec3 asStoredValue(vec3 v) {
    v = clamp(v, 0.0, 1.0);
    return mix(v / 12.92, pow((v + 0.055) / 1.055, vec3(2.4)), greaterThan(v, vec3(0.04045)));
}

// Unit vectors as colours: (x, y, z) * 0.5 + 0.5.
vec3 asDirection(vec3 d) { return asStoredValue(d * 0.5 + 0.5); }

vec3 debugColor(int view, Surface s, vec2 uv, vec3 tangentLight, vec3 diffuse) {
    if (view == DEBUG_BASE_COLOR) return s.baseColor.rgb;
    if (view == DEBUG_NORMAL) return asDirection(s.normal);
    if (view == DEBUG_GEOMETRIC_NORMAL) return asDirection(s.worldFrame[2]);
    if (view == DEBUG_TANGENT) return asDirection(s.worldFrame[0]);
    if (view == DEBUG_BITANGENT) return asDirection(s.worldFrame[1]);
    if (view == DEBUG_UV) return asStoredValue(vec3(fract(uv), 0.0));
    if (view == DEBUG_NORMAL_TEXEL) return asStoredValue(s.normalTexel);
    if (view == DEBUG_TANGENT_LIGHT) return asDirection(tangentLight);
    if (view == DEBUG_DIFFUSE) return diffuse;
    if (view == DEBUG_METALLIC_ROUGHNESS) return asStoredValue(vec3(0.0, s.roughness, s.metallic));
    if (view == DEBUG_OCCLUSION) return asStoredValue(vec3(s.occlusion));
    if (view == DEBUG_EMISSIVE) return s.emissive;
    return vec3(1.0, 0.0, 1.0);
}

#endif
