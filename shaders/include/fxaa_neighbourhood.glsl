// FXAA's first look at a pixel: whether the luma contrast of it and its four
// neighbours makes it an edge pixel (fxaa_edges.comp), and the values the
// filter starts from (fxaa_filter.comp).
#ifndef FXAA_NEIGHBOURHOOD_GLSL
#define FXAA_NEIGHBOURHOOD_GLSL

#include "shader_interface.h"

layout(set = kPostSet, binding = kPostEncodedBinding) uniform sampler2D sceneEncoded;

// Local contrast that counts as an edge, relative to the brightest of the
// five texels, and an absolute floor below which dark noise is left alone
// (FXAA 3.11's "high quality" settings).
const float kEdgeThreshold = 0.125;
const float kEdgeThresholdMin = 0.0625;

// Encoded green: most of perceived brightness, and what gathers read.
float luma(vec3 encoded) { return encoded.g; }

// The centre's luma m and its neighbours' (north, west, east, south): their
// largest less their smallest, and whether that makes the centre an edge.
float lumaRange(float m, float n, float w, float e, float s, out bool edge) {
    const float lumaMax = max(m, max(max(n, s), max(w, e)));
    const float lumaMin = min(m, min(min(n, s), min(w, e)));
    const float range = lumaMax - lumaMin;
    edge = range >= max(kEdgeThresholdMin, lumaMax * kEdgeThreshold);
    return range;
}

struct Neighbourhood {
    vec4 centre;  // as stored
    // The 2x2 blocks that share the centre, toward the top left and toward
    // the bottom right (x, y of each component: (0,1), (1,1), (1,0), (0,0)
    // in its block).
    vec4 topLeft;
    vec4 bottomRight;
    float lumaM, lumaN, lumaW, lumaE, lumaS;
    float range;  // the five lumas' largest less their smallest
};

// Pixel p, at uv, in an image of texels `texel` across: two gathers read the whole neighbourhood.
Neighbourhood neighbourhood(ivec2 p, vec2 uv, vec2 texel) {
    Neighbourhood n;
    n.centre = texelFetch(sceneEncoded, p, 0);
    n.topLeft = textureGather(sceneEncoded, uv - 0.5 * texel, 1);
    n.bottomRight = textureGather(sceneEncoded, uv + 0.5 * texel, 1);
    n.lumaM = n.topLeft.y;  // the centre, as fxaa_edges.comp's gathers read it
    n.lumaN = n.topLeft.z;
    n.lumaW = n.topLeft.x;
    n.lumaE = n.bottomRight.z;
    n.lumaS = n.bottomRight.x;
    bool edge;
    n.range = lumaRange(n.lumaM, n.lumaN, n.lumaW, n.lumaE, n.lumaS, edge);
    return n;
}

#endif
