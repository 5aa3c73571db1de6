#version 460
// FXAA's first draw (post_aa.frag is the second): every pixel as stored,
// and in the depth buffer which are on an edge: depth 0, which the second
// draw's triangle (at depth 0) passes, and 1 elsewhere.
#extension GL_GOOGLE_include_directive : require
#include "fxaa_neighbourhood.glsl"

layout(location = 0) out vec4 outColor;

void main() {
    const vec2 texel = 1.0 / vec2(textureSize(sceneEncoded, 0));
    const Neighbourhood n = neighbourhood(ivec2(gl_FragCoord.xy), gl_FragCoord.xy * texel, texel);
    outColor = n.centre;
    gl_FragDepth = n.edge ? 0.0 : 1.0;
}
