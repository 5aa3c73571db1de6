#version 460
#extension GL_GOOGLE_include_directive : require
// The trivial reference: position alone, so that what remains of the main
// pass is rasterisation, depth testing and the framebuffer writes.
#define VERTEX_SHADER
#include "reference_draw.glsl"

layout(set = kReferenceViewSet, binding = kReferenceViewBinding, std140) uniform ReferenceViewBlock {
    ReferenceUniforms view;
};

void main() {
    gl_Position = view.viewProjection * (draw.model * vec4(inPosition, 1.0));
}
