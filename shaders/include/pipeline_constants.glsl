// The specialization constants of the scene pipelines (their ids in
// shader_interface.h): the alpha mode, debug view, display transform, how
// environments are stored, the material's layers, textures and unlitness,
// and whether the draw reflects a probe are fixed per pipeline, so the
// compiler removes what a pipeline never runs. (lavapipe runs both sides of
// every branch, so a texture a material lacks would otherwise still be
// sampled in each of its fragments. Shared pipelines sample stand-ins for
// them on purpose: engine/src/upload/shared_variants.h.)
#ifndef PIPELINE_CONSTANTS_GLSL
#define PIPELINE_CONSTANTS_GLSL

#include "shader_interface.h"

layout(constant_id = kSpecAlphaMode) const int pipelineAlphaMode = kAlphaOpaque;
layout(constant_id = kSpecDebugView) const int pipelineDebugView = kDebugNone;
layout(constant_id = kSpecTonemap) const int pipelineTonemap = kTonemapNeutral;
layout(constant_id = kSpecLayers) const int pipelineLayers = kLayerClearcoat | kLayerTransmission | kLayerSpecularTextures;
layout(constant_id = kSpecEnvironmentMap) const int pipelineEnvironmentMap = kEnvironmentCube;
layout(constant_id = kSpecTextures) const int pipelineTextures = (1 << kTextureSlots) - 1;
layout(constant_id = kSpecUnlit) const int pipelineUnlit = 0;
layout(constant_id = kSpecReflectsProbe) const int pipelineReflectsProbe = 1;

bool pipelineHas(int layer) { return (pipelineLayers & layer) != 0; }
bool hasTexture(int slot) { return (pipelineTextures & (1 << slot)) != 0; }

#endif
