#version 460
// Fast approximate anti-aliasing, after Timothy Lottes's FXAA 3.11 "quality"
// algorithm as he described it: find pixels on a luma edge, tell which way
// the edge runs, walk along it to both of its ends, and blend each pixel with
// its neighbour across the edge by how far it lies from the nearer end (the
// shorter the way to that end, the more of the edge's staircase it is).
// Sub-pixel features (a lone bright texel) are softened by how much they
// stand out from their neighbourhood.
//
// Colour space: edges are found in a perceptual luma, the stored
// sRGB-encoded green (the UNORM view; FXAA 3.11's green-as-luma, which lets
// two gathers read the whole neighbourhood); the blend itself is a bilinear fetch
// through the sRGB view, so it mixes linear light, as partial coverage does,
// and the result is encoded here once, for the UNORM view of the target.
//
// The second of two passes: fxaa_edges.comp listed the edge pixels, and one
// invocation here filters each of them into the colour image, which holds
// the scene image's copy. (lavapipe runs both sides of every branch, eight
// invocations to a vector: a pass over every pixel that skipped the others
// would still pay for them.)
#extension GL_GOOGLE_include_directive : require
#include "fxaa_edge_list.glsl"
#include "fxaa_neighbourhood.glsl"
#include "srgb_encode.glsl"

layout(local_size_x = kFxaaFilterGroupSize) in;
layout(set = kPostSet, binding = kPostLinearBinding) uniform sampler2D sceneLinear;
layout(set = kPostSet, binding = kPostOutputBinding, rgba8) uniform writeonly image2D outputEncoded;

// How much of a sub-pixel feature's contrast is blended away (0 to 1).
const float kSubpixelQuality = 0.75;
// Steps along the edge in texels (FXAA 3.11's preset 12); the later, longer
// steps trade precision for reach on long, shallow edges. Steps of 1.5 read
// two texels at once.
const int kSearchSteps = 5;
const float kStep[kSearchSteps] = float[](1.0, 1.5, 2.0, 4.0, 12.0);

ivec2 lastTexel;
float lumaAt(ivec2 p) { return luma(texelFetch(sceneEncoded, clamp(p, ivec2(0), lastTexel), 0).rgb); }
float lumaBetween(vec2 uv) { return luma(textureLod(sceneEncoded, uv, 0.0).rgb); }

void filterPixel(ivec2 p) {
    const ivec2 size = textureSize(sceneEncoded, 0);
    lastTexel = size - 1;
    const vec2 texel = 1.0 / vec2(size);
    const vec2 uv = (vec2(p) + 0.5) * texel;  // the pixel's centre

    const Neighbourhood n = neighbourhood(p, uv, texel);
    const vec4 centre = n.centre;
    const vec4 topLeft = n.topLeft;
    const vec4 bottomRight = n.bottomRight;
    const float lumaM = n.lumaM, lumaN = n.lumaN, lumaW = n.lumaW, lumaE = n.lumaE, lumaS = n.lumaS;
    const float range = n.range;

    const float lumaNW = topLeft.w;
    const float lumaNE = lumaAt(p + ivec2(1, -1));
    const float lumaSW = lumaAt(p + ivec2(-1, 1));
    const float lumaSE = bottomRight.y;

    // How far the centre stands out from a low-pass of its neighbourhood,
    // relative to the local contrast: near 1 for a lone texel, near 0 on a
    // straight edge.
    const float lowPass = (2.0 * (lumaN + lumaS + lumaW + lumaE) + (lumaNW + lumaNE + lumaSW + lumaSE)) / 12.0;
    const float standOut = smoothstep(0.0, 1.0, clamp(abs(lowPass - lumaM) / range, 0.0, 1.0));
    const float subpixelBlend = standOut * standOut * kSubpixelQuality;

    // Second differences across rows and across columns: the larger says
    // whether the edge runs horizontally (luma changes from row to row).
    const float acrossRows =
        abs(lumaNW + lumaSW - 2.0 * lumaW) + 2.0 * abs(lumaN + lumaS - 2.0 * lumaM) + abs(lumaNE + lumaSE - 2.0 * lumaE);
    const float acrossColumns =
        abs(lumaNW + lumaNE - 2.0 * lumaN) + 2.0 * abs(lumaW + lumaE - 2.0 * lumaM) + abs(lumaSW + lumaSE - 2.0 * lumaS);
    const bool horizontal = acrossRows >= acrossColumns;

    // The neighbour across the edge is on the side of the steeper gradient.
    const float lumaBefore = horizontal ? lumaN : lumaW;
    const float lumaAfter = horizontal ? lumaS : lumaE;
    const float gradientBefore = abs(lumaBefore - lumaM);
    const float gradientAfter = abs(lumaAfter - lumaM);
    const bool before = gradientBefore >= gradientAfter;
    const float across = (horizontal ? texel.y : texel.x) * (before ? -1.0 : 1.0);
    // Bilinear reads on the boundary between the two rows (or columns) see
    // their average, which changes when either side of the edge ends.
    const float lumaEdge = 0.5 * (lumaM + (before ? lumaBefore : lumaAfter));
    const float endThreshold = 0.25 * max(gradientBefore, gradientAfter);

    const vec2 acrossStep = horizontal ? vec2(0.0, across) : vec2(across, 0.0);
    const vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    const vec2 onEdge = uv + 0.5 * acrossStep;

    vec2 uvNegative = onEdge - along * kStep[0];
    vec2 uvPositive = onEdge + along * kStep[0];
    float endNegative = lumaBetween(uvNegative) - lumaEdge;
    float endPositive = lumaBetween(uvPositive) - lumaEdge;
    bool doneNegative = abs(endNegative) >= endThreshold;
    bool donePositive = abs(endPositive) >= endThreshold;
    for (int i = 1; i < kSearchSteps && !(doneNegative && donePositive); ++i) {
        if (!doneNegative) {
            uvNegative -= along * kStep[i];
            endNegative = lumaBetween(uvNegative) - lumaEdge;
            doneNegative = abs(endNegative) >= endThreshold;
        }
        if (!donePositive) {
            uvPositive += along * kStep[i];
            endPositive = lumaBetween(uvPositive) - lumaEdge;
            donePositive = abs(endPositive) >= endThreshold;
        }
    }

    const float distanceNegative = horizontal ? uv.x - uvNegative.x : uv.y - uvNegative.y;
    const float distancePositive = horizontal ? uvPositive.x - uv.x : uvPositive.y - uv.y;
    const bool negativeCloser = distanceNegative < distancePositive;
    const float edgeLength = distanceNegative + distancePositive;
    // Only the end where the edge steps toward this pixel's side (its luma
    // moves away from the centre's) blends it; at the other end the
    // staircase belongs to the neighbour.
    const bool centreBelowEdge = lumaM < lumaEdge;
    const bool stepsHere = ((negativeCloser ? endNegative : endPositive) < 0.0) != centreBelowEdge;
    const float edgeBlend = stepsHere ? 0.5 - min(distanceNegative, distancePositive) / edgeLength : 0.0;

    const float blend = max(edgeBlend, subpixelBlend);
    if (blend <= 0.0) return;  // the copy is the answer
    const vec4 mixed = textureLod(sceneLinear, uv + blend * acrossStep, 0.0);
    imageStore(outputEncoded, p, vec4(srgbEncode(mixed.rgb), centre.a));
}

void main() {
    // Rows of workgroups, kFxaaFilterMaxGroups to a row.
    const uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
    const uint i = group * kFxaaFilterGroupSize + gl_LocalInvocationID.x;
    if (i >= header.count) return;
    const uint packed = pixels[i];
    filterPixel(ivec2(packed & 0xffffu, packed >> 16));
}
