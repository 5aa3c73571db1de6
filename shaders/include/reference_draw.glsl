// What every reference shader reads: the vertex layout's attributes the
// reference uses, and its push constants.
#ifndef REFERENCE_DRAW_GLSL
#define REFERENCE_DRAW_GLSL

#include "reference_interface.h"

layout(push_constant, std430) uniform ReferenceDrawBlock {
    ReferenceDraw draw;
};

#ifdef VERTEX_SHADER
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
#endif

#endif
