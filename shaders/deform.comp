#version 460
// Poses one primitive's vertices (glTF's order: morph targets, then the
// skin) into the posed copy its deformed instance draws.
#extension GL_GOOGLE_include_directive : require
#define DEFORM_SET 0
#include "deform.glsl"

layout(local_size_x = DEFORM_GROUP_SIZE) in;

// engine::Vertex: position 0-2, normal 3-5, tangent 6-9, uv0, uv1, colour.
const uint kVertexFloats = 18;

layout(set = 0, binding = kDeformVertexBinding, std430) buffer Vertices { float vertices[]; };

layout(push_constant, std430) uniform Constants { DeformConstants pc; };

vec3 readVec3(uint at) { return vec3(vertices[at], vertices[at + 1], vertices[at + 2]); }
void writeVec3(uint at, vec3 v) {
    vertices[at] = v.x;
    vertices[at + 1] = v.y;
    vertices[at + 2] = v.z;
}

void main() {
    const uint v = gl_GlobalInvocationID.x;
    if (v >= pc.vertexCount) return;
    const uint source = (pc.sourceVertex + v) * kVertexFloats;
    const uint posed = (pc.posedVertex + v) * kVertexFloats;
    vec3 position = readVec3(source);
    vec3 normal = readVec3(source + 3);
    vec3 tangent = readVec3(source + 6);
    deformVertex(pc, v, position, normal, tangent);
    for (uint i = 0; i < kVertexFloats; ++i) vertices[posed + i] = vertices[source + i];
    writeVec3(posed, position);
    writeVec3(posed + 3, normal);
    writeVec3(posed + 6, tangent);
}
