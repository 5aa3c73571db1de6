// glTF's deformation of one vertex: its morph targets, then its skin. The
// deformation pass (deform.comp) and the deforming mesh vertex shader
// (mesh_deformed.vert) both run it, reading these buffers in set DEFORM_SET.
#ifndef DEFORM_GLSL
#define DEFORM_GLSL

#include "deform_interface.h"

struct SkinInfluences {
    uvec4 joints[2];
    vec4 weights[2];
};
struct MorphDelta {
    vec4 position, normal, tangent;
};

layout(set = DEFORM_SET, binding = kDeformInfluenceBinding, std430) readonly buffer Influences {
    SkinInfluences influences[];
};
layout(set = DEFORM_SET, binding = kDeformMorphBinding, std430) readonly buffer Morphs { MorphDelta morphs[]; };
layout(set = DEFORM_SET, binding = kDeformJointBinding, std430) readonly buffer Joints { mat4 joints[]; };
layout(set = DEFORM_SET, binding = kDeformWeightBinding, std430) readonly buffer Weights { float weights[]; };

// Vertex v of the primitive (or run) that `c` describes.
void deformVertex(DeformConstants c, uint v, inout vec3 position, inout vec3 normal, inout vec3 tangent) {
    for (uint t = 0; t < c.morphTargets; ++t) {
        const float w = weights[c.firstWeight + t];
        if (w == 0.0) continue;
        const MorphDelta d = morphs[c.firstMorphDelta + t * c.morphStride + v];
        position += w * d.position.xyz;
        normal += w * d.normal.xyz;
        tangent += w * d.tangent.xyz;
    }

    if (c.firstJoint != kDeformNone) {
        const SkinInfluences influence = influences[c.firstInfluence + v];
        mat4 skin = mat4(0.0);
        mat3 normalSkin = mat3(0.0);
        for (int set = 0; set < 2; ++set)
            for (int i = 0; i < 4; ++i) {
                const float w = influence.weights[set][i];
                if (w == 0.0) continue;
                const uint joint = c.firstJoint + 2 * influence.joints[set][i];
                skin += w * joints[joint];
                normalSkin += w * mat3(joints[joint + 1]);
            }
        position = (skin * vec4(position, 1.0)).xyz;
        normal = normalSkin * normal;
        tangent = mat3(skin) * tangent;
    }

    // Unit vectors again; the mesh vertex shader falls back where these vanish.
    if (dot(normal, normal) > 1e-20) normal = normalize(normal);
    if (dot(tangent, tangent) > 1e-20) tangent = normalize(tangent);
}

#endif
