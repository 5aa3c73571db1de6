#version 460
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "draw.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec2 outUv0;
layout(location = 4) out vec2 outUv1;
layout(location = 5) out vec4 outColor;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    outWorldPosition = world.xyz;
    outNormal = mat3(draw.normalMatrix) * inNormal;
    // Tangents transform with the model matrix; w (handedness, or 0 for "none")
    // passes through, and a mirroring transform flips the handedness.
    outTangent = vec4(mat3(draw.model) * inTangent.xyz, inTangent.w * draw.normalMatrix[3][3]);
    outUv0 = inUv0;
    outUv1 = inUv1;
    outColor = inColor;
    gl_Position = frame.viewProjection * world;
}
