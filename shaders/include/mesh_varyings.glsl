// What the mesh vertex shader hands the fragment shader: the surface's
// world-space frame, position and texture inputs, and nothing per light.
// Lighting happens in each surface point's tangent frame: the fragment
// shader carries the view vector and every light vector into the
// interpolated frame and lights the normal-map normal there. On a CPU
// rasteriser every interpolated float costs per fragment, so a scene with
// many lights costs no more varyings than one with a single light.
#ifndef MESH_VARYINGS_GLSL
#define MESH_VARYINGS_GLSL

#ifdef VERTEX_SHADER
#define VARYING out
#else
#define VARYING in
#endif

layout(location = 0) VARYING vec3 vWorldPosition;
layout(location = 1) VARYING vec3 vWorldNormal;
layout(location = 2) VARYING vec4 vWorldTangent;  // w: the bitangent's sign (glTF's w, times the mirroring)
layout(location = 3) VARYING vec4 vUv;            // xy: TEXCOORD_0, zw: TEXCOORD_1
layout(location = 4) VARYING vec4 vColor;

#endif
