#version 460
#extension GL_GOOGLE_include_directive : require
// One triangle covering the screen, with the view direction at its corners:
// the direction through a pixel (not normalised) is an affine function of
// its position on screen wherever an unprojected point's w does not depend
// on that position (perspective projections, off-axis ones too, and
// orthographic ones: every View the engine makes), so interpolation gives
// each pixel its own.
#include "frame.glsl"

layout(location = 0) out vec2 outNdc;
layout(location = 1) out vec3 outDirection;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    outNdc = p;
    // Two points on the corner's ray (reverse-Z: depth 1 is the near plane).
    vec4 nearPoint = frame.inverseViewProjection * vec4(p, 1.0, 1.0);
    vec4 midPoint = frame.inverseViewProjection * vec4(p, 0.5, 1.0);
    outDirection = midPoint.xyz / midPoint.w - nearPoint.xyz / nearPoint.w;
    gl_Position = vec4(p, 0.0, 1.0);
}
