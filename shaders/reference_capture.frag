#version 460
#extension GL_GOOGLE_include_directive : require
// The naive probe capture's shading: base colour, Lambert and a constant
// ambient term.
#include "reference_material.glsl"

layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec2 vUv;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = normalize(vNormal);
    float lambert = max(dot(n, normalize(vec3(0.4, 0.8, 0.3))), 0.0);
    outColor = vec4(baseColor(vUv).rgb * (0.25 + 0.75 * lambert), 1.0);
}
