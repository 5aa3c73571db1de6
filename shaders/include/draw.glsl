// Per-draw push constants; mirrored by engine/src/gpu/gpu_types.h.
#ifndef DRAW_GLSL
#define DRAW_GLSL

layout(push_constant, std430) uniform DrawConstants {
    mat4 model;
    mat4 normalMatrix;  // inverse transpose of the model matrix's upper 3x3; [3][3] is the sign of its determinant
} draw;

#endif
