#version 460
// Dynamic resolution's upscale: the corner of the scene image that the main
// pass drew (drawnWidth x drawnHeight texels) stretched over the whole output,
// which is the scene image's size, with a Catmull-Rom bicubic filter of the
// stored, sRGB-encoded values (the UNORM view), written as they come out.
// Filtering the perceptual values, as upscalers of FSR 1's kind do, rings
// less visibly at bright edges than filtering linear light, and on lavapipe
// it costs some 40% less: no tap decodes its four texels from sRGB, and
// nothing is encoded after. The sixteen weighted
// texels are read as five bilinear taps: where two neighbouring weights have
// one sign, one bilinear read at the point where their weights divide gives
// their weighted sum; the four corner taps, whose weights are the smallest,
// are dropped and the rest renormalised (the published "bicubic in fewer
// taps" arrangement). Reads are clamped to the drawn corner's texel centres,
// so nothing outside it bleeds in.
#extension GL_GOOGLE_include_directive : require
#include "shader_interface.h"

layout(set = kPostSet, binding = kPostEncodedBinding) uniform sampler2D sceneEncoded;
layout(push_constant) uniform Push { PostConstants post; };
layout(location = 0) out vec4 outColor;

vec2 sceneSize;
vec2 lowest, highest;  // the drawn corner's first and last texel centres, in texels

vec4 tap(vec2 texels) { return textureLod(sceneEncoded, clamp(texels, lowest, highest) / sceneSize, 0.0); }

void main() {
    sceneSize = vec2(textureSize(sceneEncoded, 0));
    const vec2 drawn = vec2(post.drawnWidth, post.drawnHeight);
    lowest = vec2(0.5);
    highest = drawn - 0.5;
    // This output pixel's centre in the drawn corner, in texels.
    const vec2 position = gl_FragCoord.xy * drawn / sceneSize;
    const vec2 centre1 = floor(position - 0.5) + 0.5;  // the texel centre at or before it
    const vec2 f = position - centre1;

    // Catmull-Rom weights of the texels at centre1 - 1, centre1, + 1, + 2.
    const vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    const vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    const vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    const vec2 w3 = f * f * (-0.5 + 0.5 * f);
    const vec2 w12 = w1 + w2;
    const vec2 between = centre1 + w2 / w12;  // the middle two texels in one bilinear read
    const vec2 before = centre1 - 1.0;
    const vec2 after = centre1 + 2.0;

    vec4 sum = tap(between) * (w12.x * w12.y);
    sum += tap(vec2(between.x, before.y)) * (w12.x * w0.y);
    sum += tap(vec2(between.x, after.y)) * (w12.x * w3.y);
    sum += tap(vec2(before.x, between.y)) * (w0.x * w12.y);
    sum += tap(vec2(after.x, between.y)) * (w3.x * w12.y);
    const float weight = w12.x * w12.y + w12.x * w0.y + w12.x * w3.y + w0.x * w12.y + w3.x * w12.y;
    // The negative lobes under- and overshoot at hard edges.
    outColor = clamp(sum / weight, 0.0, 1.0);
}
