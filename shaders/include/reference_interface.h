// The reference passes' interface (engine/src/passes/reference_pass.cpp and
// shaders/reference_*), compiled as C++ and as GLSL like shader_interface.h:
// a deliberately minimal forward renderer against which the frame benchmark
// reads the renderer's figures. Set 1 is the renderer's material set
// (shader_interface.h), whose textures the reference samples; the material's
// uniforms are not read.
#ifndef REFERENCE_INTERFACE_H
#define REFERENCE_INTERFACE_H

#include "shader_interface.h"

#ifdef __cplusplus
namespace engine::gpu {
#define REFERENCE_CONSTANT(name, value) constexpr int32_t name = value
#else
#define REFERENCE_CONSTANT(name, value) const int name = value
#endif

REFERENCE_CONSTANT(kReferenceViewSet, 0);  // ReferenceUniforms
REFERENCE_CONSTANT(kReferenceViewBinding, 0);
REFERENCE_CONSTANT(kReferenceMaterialSet, 1);     // the renderer's material set
REFERENCE_CONSTANT(kReferenceEnvironmentSet, 2);  // the one cube map a draw reflects
REFERENCE_CONSTANT(kReferenceEnvironmentBinding, 0);

// The main pass's view, for every draw.
struct ReferenceUniforms {
    mat4 viewProjection;
    vec4 eye;             // xyz
    vec4 lightDirection;  // xyz: the direction the light travels (unit)
};

// Per draw. The captures use viewProjection (their face's); the main pass
// takes it from ReferenceUniforms.
struct ReferenceDraw {
    mat4 model;
    mat4 viewProjection;
};

#undef REFERENCE_CONSTANT
#ifdef __cplusplus
}  // namespace engine::gpu
#endif

#endif
