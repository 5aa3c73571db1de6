#version 460
// Supersampling's resolve: each output pixel is the mean, in linear light,
// of the supersampling x supersampling scene texels it covers (a box filter:
// the exact pixel-area average of what the scene image holds).
#extension GL_GOOGLE_include_directive : require
#include "shader_interface.h"
#include "srgb_encode.glsl"

layout(set = kPostSet, binding = kPostLinearBinding) uniform sampler2D sceneLinear;
layout(push_constant) uniform Push { PostConstants post; };
layout(location = 0) out vec4 outColor;

void main() {
    const int n = post.supersampling;
    const ivec2 first = ivec2(gl_FragCoord.xy) * n;
    vec4 sum = vec4(0.0);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) sum += texelFetch(sceneLinear, first + ivec2(x, y), 0);
    const vec4 mean = sum / float(n * n);
    outColor = vec4(srgbEncode(mean.rgb), mean.a);
}
