// Per-draw push constants; mirrored by engine/src/gpu/gpu_types.h.
#ifndef DRAW_GLSL
#define DRAW_GLSL

layout(push_constant, std430) uniform DrawConstants {
    mat4 model;
    // The inverse transpose of the model matrix's upper 3x3, by columns;
    // normalColumns[0].w is the sign of its determinant.
    vec4 normalColumns[3];
    // x: the factor on the bound environment map's radiance (the sky's
    // intensity for the static environment, 1 for a probe's capture).
    vec4 environment;
} draw;

mat3 normalMatrix() { return mat3(draw.normalColumns[0].xyz, draw.normalColumns[1].xyz, draw.normalColumns[2].xyz); }
float determinantSign() { return draw.normalColumns[0].w; }

#endif
