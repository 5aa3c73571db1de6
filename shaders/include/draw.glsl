// Per-draw push constants.
#ifndef DRAW_GLSL
#define DRAW_GLSL

#include "shader_interface.h"

layout(push_constant, std430) uniform DrawBlock {
    DrawConstants draw;
};

mat3 normalMatrix() { return mat3(draw.normalColumn0, draw.normalColumn1, draw.normalColumn2); }

#endif
