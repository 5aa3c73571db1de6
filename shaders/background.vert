#version 460
// One triangle covering the screen; the fragment shader finds each pixel's
// view direction.
layout(location = 0) out vec2 outNdc;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    outNdc = p;
    gl_Position = vec4(p, 0.0, 1.0);
}
