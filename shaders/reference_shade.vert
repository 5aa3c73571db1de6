#version 460
#extension GL_GOOGLE_include_directive : require
// The naive reference's vertex shader: world-space position, normal and
// tangent (the model matrix's upper 3x3, no inverse transpose) and uv.
#define VERTEX_SHADER
#include "reference_draw.glsl"

layout(set = kReferenceViewSet, binding = kReferenceViewBinding, std140) uniform ReferenceViewBlock {
    ReferenceUniforms view;
};

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec4 vTangent;
layout(location = 3) out vec2 vUv;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    mat3 linear = mat3(draw.model);
    vPosition = world.xyz;
    vNormal = linear * inNormal;
    vTangent = vec4(linear * inTangent.xyz, inTangent.w);
    vUv = inUv0;
    gl_Position = view.viewProjection * world;
}
