#version 460
// Dynamic resolution's upscale: the corner of the scene image that the main
// pass drew (drawnWidth x drawnHeight texels) stretched over the whole output
// with a Catmull-Rom bicubic filter of the stored, sRGB-encoded values (the
// UNORM views), written as they come out. Filtering the perceptual values,
// as upscalers of FSR 1's kind do, rings less visibly at bright edges than
// filtering linear light, and costs less: nothing is decoded from sRGB or
// encoded after.
//
// One invocation per drawn texel: it reads the 4 x 4 texels around it once
// and writes every output pixel whose centre lies between its centre and the
// next texel's (about ten at the floor's 5/16), where a fragment shader would
// read sixteen texels for each pixel: on lavapipe 3 against 7 ms at 1280x720.
// Invocations run from -1 (the pixels before the first texel's centre) to
// the last texel. Reads are clamped to the drawn corner, so nothing outside
// it bleeds in.
#extension GL_GOOGLE_include_directive : require
#include "shader_interface.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = kUpscaleSet, binding = kUpscaleSceneBinding) uniform sampler2D sceneEncoded;
layout(set = kUpscaleSet, binding = kUpscaleOutputBinding, rgba8) uniform writeonly image2D outputEncoded;
layout(push_constant) uniform Push { PostConstants post; };

vec2 drawn, outputSize;

// Where an output pixel's centre falls in the drawn corner, in texels.
vec2 positionOf(vec2 pixel) { return (pixel + 0.5) * drawn / outputSize; }

// The first output pixel x (along one axis, of `size`) whose centre lies at
// or past texel t's centre: (x + 0.5) * drawn / size >= t + 0.5, that is
// x >= ((2t + 1) size - drawn) / (2 drawn), in integers, so that the
// invocations of t and t + 1 agree exactly on where one's pixels end.
int firstPixelFrom(int t, int drawnSide, int size) {
    const int numerator = (2 * t + 1) * size - drawnSide, denominator = 2 * drawnSide;
    // The smallest x with x * denominator >= numerator: a float quotient,
    // set right by products (lavapipe divides integers lane by lane).
    int x = int(ceil(float(numerator) / float(denominator)));
    if ((x - 1) * denominator >= numerator) x -= 1;
    else if (x * denominator < numerator) x += 1;
    return clamp(x, 0, size);
}

vec4 weights(float f) {
    return vec4(f * (-0.5 + f * (1.0 - 0.5 * f)), 1.0 + f * f * (-2.5 + 1.5 * f), f * (0.5 + f * (2.0 - 1.5 * f)),
                f * f * (-0.5 + 0.5 * f));
}

void main() {
    drawn = vec2(post.drawnWidth, post.drawnHeight);
    outputSize = vec2(imageSize(outputEncoded));
    const ivec2 texel = ivec2(gl_GlobalInvocationID.xy) - 1;
    const ivec2 last = ivec2(post.drawnWidth, post.drawnHeight) - 1;
    if (any(greaterThan(texel, last))) return;
    const ivec2 size = imageSize(outputEncoded);
    const ivec2 from = ivec2(firstPixelFrom(texel.x, post.drawnWidth, size.x),
                             firstPixelFrom(texel.y, post.drawnHeight, size.y));
    const ivec2 to = ivec2(firstPixelFrom(texel.x + 1, post.drawnWidth, size.x),
                           firstPixelFrom(texel.y + 1, post.drawnHeight, size.y));
    if (any(greaterThanEqual(from, to))) return;

    vec4 around[4][4];  // [row][column], from texel - 1 to texel + 2
    for (int j = 0; j < 4; ++j) {
        const int y = clamp(texel.y - 1 + j, 0, last.y);
        for (int i = 0; i < 4; ++i)
            around[j][i] = texelFetch(sceneEncoded, ivec2(clamp(texel.x - 1 + i, 0, last.x), y), 0);
    }
    for (int y = from.y; y < to.y; ++y) {
        const vec4 wy = weights(positionOf(vec2(0.0, y)).y - 0.5 - float(texel.y));
        vec4 rows[4];  // each column's texels weighed down the rows
        for (int i = 0; i < 4; ++i)
            rows[i] = around[0][i] * wy.x + around[1][i] * wy.y + around[2][i] * wy.z + around[3][i] * wy.w;
        for (int x = from.x; x < to.x; ++x) {
            const vec4 wx = weights(positionOf(vec2(x, 0.0)).x - 0.5 - float(texel.x));
            const vec4 sum = rows[0] * wx.x + rows[1] * wx.y + rows[2] * wx.z + rows[3] * wx.w;
            // The negative lobes under- and overshoot at hard edges.
            imageStore(outputEncoded, ivec2(x, y), clamp(sum, 0.0, 1.0));
        }
    }
}
