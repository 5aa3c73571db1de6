// The mesh vertex shader, of rigid meshes (mesh.vert) and, with
// DEFORMED_VERTICES defined, of skinned and morphed ones posed as they are
// drawn (mesh_deformed.vert).
#define VERTEX_SHADER
#include "draw.glsl"
#include "frame.glsl"
#include "mesh_varyings.glsl"
#include "paraboloid_warp.glsl"
#ifdef DEFORMED_VERTICES
#define DEFORM_SET kDeformSet
#include "deform.glsl"
layout(set = kDeformSet, binding = kDeformDrawBinding, std430) readonly buffer DeformDraws {
    DeformConstants deformDraws[];
};
#endif

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

out float gl_ClipDistance[1];

// A unit vector perpendicular to n, for surfaces without a tangent. The
// frame is interpolated, so it must turn smoothly across a surface: the
// horizontal direction around world +Y does, except within a degree of
// straight up or down.
vec3 perpendicular(vec3 n) {
    vec3 t = cross(vec3(0, 1, 0), n);
    return dot(t, t) > 3e-4 ? normalize(t) : normalize(cross(n, vec3(0, 0, 1)));
}

void main() {
    vec3 position = inPosition;
    vec3 normal = inNormal;
    vec3 tangent = inTangent.xyz;
#ifdef DEFORMED_VERTICES
    // This draw's primitive; its vertices are the scene's, as loaded.
    const DeformConstants deform = deformDraws[gl_InstanceIndex];
    deformVertex(deform, uint(gl_VertexIndex) - deform.sourceVertex, position, normal, tangent);
#endif

    vec4 world = draw.model * vec4(position, 1.0);
    vWorldPosition = world.xyz;

    // An orthonormal frame (so that vectors keep their lengths in it):
    // glTF's bitangent is w * cross(N, T); a mirroring model matrix
    // (a negative determinant) flips the handedness.
    vec3 n = normalMatrix() * normal;
    n = dot(n, n) > 1e-20 ? normalize(n) : vec3(0, 0, 1);
    vec3 t = mat3(draw.model) * tangent;
    t -= n * dot(n, t);
    t = inTangent.w != 0.0 && dot(t, t) > 1e-20 ? normalize(t) : perpendicular(n);
    float handedness = (inTangent.w < 0.0 ? -1.0 : 1.0) * draw.determinantSign;
    vWorldNormal = n;
    vWorldTangent = vec4(t, handedness);
    vUv = vec4(inUv0, inUv1);
    vColor = inColor;
    if (frame.paraboloidNear > 0.0) {
        gl_Position = paraboloidPosition((frame.view * world).xyz, frame.paraboloidNear, gl_ClipDistance[0]);
    } else {
        gl_Position = frame.viewProjection * world;
        gl_ClipDistance[0] = 1.0;
    }
}
