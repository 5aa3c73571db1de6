#version 460
// One triangle covering the target; the post shaders address pixels by
// gl_FragCoord, so it passes nothing on.
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    gl_Position = vec4(p, 0.0, 1.0);
}
