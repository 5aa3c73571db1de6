#version 460
// Dynamic resolution's upscale: the corner of the scene image that the main
// pass drew (drawnWidth x drawnHeight texels) stretched over the whole output,
// which is the scene image's size, with a Catmull-Rom bicubic filter of the
// stored, sRGB-encoded values (the UNORM view), written as they come out.
// Filtering the perceptual values, as upscalers of FSR 1's kind do, rings
// less visibly at bright edges than filtering linear light, and costs less:
// nothing is decoded from sRGB or encoded after. The filter's sixteen texels
// are read with texelFetch, which on lavapipe costs less than the five
// bilinear taps the "bicubic in fewer taps" arrangement would need (7 against
// 10 ms at 1280x720), and is exact. Reads are clamped to the drawn corner,
// so nothing outside it bleeds in.
#extension GL_GOOGLE_include_directive : require
#include "shader_interface.h"

layout(set = kPostSet, binding = kPostEncodedBinding) uniform sampler2D sceneEncoded;
layout(push_constant) uniform Push { PostConstants post; };
layout(location = 0) out vec4 outColor;

void main() {
    const vec2 drawn = vec2(post.drawnWidth, post.drawnHeight);
    const ivec2 last = ivec2(post.drawnWidth, post.drawnHeight) - 1;
    // This output pixel's centre in the drawn corner, in texels, and the
    // texel whose centre is at or before it.
    const vec2 position = gl_FragCoord.xy * drawn / vec2(textureSize(sceneEncoded, 0));
    const vec2 before = floor(position - 0.5);
    const vec2 f = position - 0.5 - before;
    const ivec2 first = ivec2(before) - 1;

    // Catmull-Rom weights of the texels first, first + 1, + 2, + 3.
    const vec2 w[4] = vec2[4](f * (-0.5 + f * (1.0 - 0.5 * f)), 1.0 + f * f * (-2.5 + 1.5 * f),
                              f * (0.5 + f * (2.0 - 1.5 * f)), f * f * (-0.5 + 0.5 * f));
    vec4 sum = vec4(0.0);
    for (int j = 0; j < 4; ++j) {
        const int y = clamp(first.y + j, 0, last.y);
        vec4 row = vec4(0.0);
        for (int i = 0; i < 4; ++i) row += texelFetch(sceneEncoded, ivec2(clamp(first.x + i, 0, last.x), y), 0) * w[i].x;
        sum += row * w[j].y;
    }
    // The negative lobes under- and overshoot at hard edges.
    outColor = clamp(sum, 0.0, 1.0);
}
