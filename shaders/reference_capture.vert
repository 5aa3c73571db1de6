#version 460
#extension GL_GOOGLE_include_directive : require
// The naive probe capture, one pass per cube face: the face's
// view-projection comes with each draw.
#define VERTEX_SHADER
#include "reference_draw.glsl"

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;

void main() {
    vNormal = mat3(draw.model) * inNormal;
    vUv = inUv0;
    gl_Position = draw.viewProjection * (draw.model * vec4(inPosition, 1.0));
}
