#version 460
#extension GL_GOOGLE_include_directive : require
#define VERTEX_SHADER
#include "draw.glsl"
#include "frame.glsl"
#include "mesh_varyings.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

// A unit vector perpendicular to n, for surfaces without a tangent. The
// light and view vectors are interpolated in each vertex's frame, so the
// frame must turn smoothly across a surface: the horizontal direction around
// world +Y does, except within a degree of straight up or down.
vec3 perpendicular(vec3 n) {
    vec3 t = cross(vec3(0, 1, 0), n);
    return dot(t, t) > 3e-4 ? normalize(t) : normalize(cross(n, vec3(0, 0, 1)));
}

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    vWorldPosition = world.xyz;

    // An orthonormal frame (so that vectors keep their lengths in it):
    // glTF's bitangent is w * cross(N, T); a mirroring model matrix
    // (a negative determinant) flips the handedness.
    vec3 n = normalMatrix() * inNormal;
    n = dot(n, n) > 1e-20 ? normalize(n) : vec3(0, 0, 1);
    vec3 t = mat3(draw.model) * inTangent.xyz;
    t -= n * dot(n, t);
    t = inTangent.w != 0.0 && dot(t, t) > 1e-20 ? normalize(t) : perpendicular(n);
    float handedness = (inTangent.w < 0.0 ? -1.0 : 1.0) * draw.determinantSign;
    vec3 b = cross(n, t) * handedness;
    vWorldNormal = n;
    vWorldTangent = t;
    vWorldBitangent = b;

    // The inverse of an orthonormal frame is its transpose.
    mat3 toTangent = transpose(mat3(t, b, n));
    vec3 toEye = frame.perspective != 0 ? frame.eye - world.xyz : -frame.forward;
    vViewTangentSpace = toTangent * toEye;
    for (int i = 0; i < kMaxLights; ++i) {
        Light light = frame.lights[i];
        vec3 toLight = light.type == kLightDirectional ? -light.direction : light.position - world.xyz;
        vLightTangentSpace[i] = i < frame.lightCount ? toTangent * toLight : vec3(0.0);
    }

    vUv0 = inUv0;
    vUv1 = inUv1;
    vColor = inColor;
    gl_Position = frame.viewProjection * world;
}
