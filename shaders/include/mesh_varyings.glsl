// What the mesh vertex shader hands the fragment shader. Lighting happens in
// each surface point's tangent frame: the vertex shader carries the view
// vector and every light vector into that frame, the rasteriser interpolates
// them, and the fragment shader lights the normal-map normal where it is.
// The world-space frame comes along for what is looked up in world space
// (environment light, reflections, debug views).
#ifndef MESH_VARYINGS_GLSL
#define MESH_VARYINGS_GLSL

#include "shader_interface.h"

#ifdef VERTEX_SHADER
#define VARYING out
#else
#define VARYING in
#endif

layout(location = 0) VARYING vec3 vWorldPosition;
layout(location = 1) VARYING vec3 vWorldNormal;
layout(location = 2) VARYING vec3 vWorldTangent;
layout(location = 3) VARYING vec3 vWorldBitangent;
layout(location = 4) VARYING vec2 vUv0;
layout(location = 5) VARYING vec2 vUv1;
layout(location = 6) VARYING vec4 vColor;
layout(location = 7) VARYING vec3 vViewTangentSpace;  // toward the eye, unnormalised
layout(location = 8) VARYING vec3 vLightTangentSpace[kMaxLights];  // toward each light, unnormalised

#endif
