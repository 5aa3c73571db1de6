#version 460
// FXAA's first pass: which pixels are on a luma edge, written compactly into
// the edge list, so that the filter (fxaa_filter.comp) runs on those alone,
// eight to a vector, and nothing else of the image is shaded twice (the post
// pass has copied it into the colour image already).
//
// One invocation per 4 x 4 block of pixels: nine gathers read the green of
// the 6 x 6 texels around it (the borders clamped, as the filter's reads
// are), where one invocation per pixel would read nine texels for each. The
// edge test is fxaa_neighbourhood.glsl's, on values its gathers read too, so
// the two passes agree exactly on which pixels are edges.
#extension GL_GOOGLE_include_directive : require
#include "fxaa_edge_list.glsl"
#include "fxaa_neighbourhood.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

const int kAround = kFxaaBlockSide + 2;  // the block and a texel on each side

void main() {
    const ivec2 size = textureSize(sceneEncoded, 0);
    const ivec2 origin = ivec2(gl_GlobalInvocationID.xy) * kFxaaBlockSide;
    if (any(greaterThanEqual(origin, size))) return;
    const vec2 texel = 1.0 / vec2(size);

    // around[y][x]: the green of texel origin + (x, y) - 1. A gather at the
    // corner its four texels share returns (0,1), (1,1), (1,0), (0,0).
    float around[kAround][kAround];
    for (int j = 0; j < kAround; j += 2)
        for (int i = 0; i < kAround; i += 2) {
            const vec4 g = textureGather(sceneEncoded, vec2(origin + ivec2(i, j)) * texel, 1);
            around[j][i] = g.w;
            around[j][i + 1] = g.z;
            around[j + 1][i] = g.x;
            around[j + 1][i + 1] = g.y;
        }

    uint edges = 0u;  // bit y * kFxaaBlockSide + x: pixel origin + (x, y)
    const ivec2 inside = min(size - origin, ivec2(kFxaaBlockSide));
    for (int y = 0; y < kFxaaBlockSide; ++y)
        for (int x = 0; x < kFxaaBlockSide; ++x) {
            bool edge;
            lumaRange(around[y + 1][x + 1], around[y][x + 1], around[y + 1][x], around[y + 1][x + 2],
                      around[y + 2][x + 1], edge);
            if (edge && x < inside.x && y < inside.y) edges |= 1u << (y * kFxaaBlockSide + x);
        }
    if (edges == 0u) return;

    const uint found = bitCount(edges);
    uint next = atomicAdd(header.count, found);
    const uint groups = (next + found + kFxaaFilterGroupSize - 1) / kFxaaFilterGroupSize;
    atomicMax(header.groupsX, min(groups, uint(kFxaaFilterMaxGroups)));
    if (groups > kFxaaFilterMaxGroups) atomicMax(header.groupsY, (groups - 1) / kFxaaFilterMaxGroups + 1);
    // Only as many rounds as the invocation of the eight with the most edge pixels has.
    while (edges != 0u) {
        const int bit = findLSB(edges);
        edges &= edges - 1u;
        const ivec2 p = origin + ivec2(bit % kFxaaBlockSide, bit / kFxaaBlockSide);
        pixels[next++] = uint(p.x) | uint(p.y) << 16;
    }
}
