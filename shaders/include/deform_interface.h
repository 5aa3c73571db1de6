// The interface of deformation (engine/src/passes/deform_pass.cpp,
// shaders/include/deform.glsl), compiled as C++ and as GLSL like
// shader_interface.h. Either a compute dispatch per posed primitive reads its
// vertices, morph deltas and skin influences and writes its posed vertices
// into the same vertex buffer (the deformation pass), or the deforming mesh
// vertex shader poses each vertex it draws, from the same buffers bound as
// set kDeformSet with one DeformConstants per draw.
#ifndef DEFORM_INTERFACE_H
#define DEFORM_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>

namespace engine::gpu {
using uint = uint32_t;
#define DEFORM_CONSTANT(name, value) constexpr uint32_t name = value
#else
#define DEFORM_CONSTANT(name, value) const uint name = value
#endif

// A literal, not a constant: a constant local size would need maintenance4.
#define DEFORM_GROUP_SIZE 64
DEFORM_CONSTANT(kDeformVertexBinding, 0);     // engine::Vertex[]: read the scene's, write the posed ones
DEFORM_CONSTANT(kDeformInfluenceBinding, 1);  // engine::SkinInfluences[]
DEFORM_CONSTANT(kDeformMorphBinding, 2);      // engine::MorphDelta[]
DEFORM_CONSTANT(kDeformJointBinding, 3);      // per joint: its matrix, then its normal matrix (mat4 each)
DEFORM_CONSTANT(kDeformWeightBinding, 4);     // float morph weights
DEFORM_CONSTANT(kDeformDrawBinding, 5);       // DeformConstants[], one per deformed primitive and frame slot
DEFORM_CONSTANT(kDeformNone, 0xffffffffu);    // `firstJoint` of an unskinned primitive

// Push constants of one dispatch over a run of a primitive's vertices (a
// dispatch has at most 65535 groups), or what a deforming draw reads at
// gl_InstanceIndex (posedVertex and vertexCount unused): every index counts
// elements of its binding.
struct DeformConstants {
    uint sourceVertex;  // the run's first vertex
    uint posedVertex;   // where its posed copy begins
    uint vertexCount;   // in the run
    uint firstInfluence;
    uint firstMorphDelta;  // target 0's delta of the run's first vertex
    uint morphStride;      // the primitive's vertex count: from one target's deltas to the next
    uint morphTargets;
    uint firstWeight;
    uint firstJoint;  // kDeformNone: not skinned; else the first matrix of the instance's skin
};

#undef DEFORM_CONSTANT
#ifdef __cplusplus
}  // namespace engine::gpu
#endif

#endif
