// The specialization constants of the scene pipelines (their ids in
// shader_interface.h): the alpha mode, debug view, display transform, the
// material layers the scene uses and how environments are stored are fixed
// per pipeline, so the compiler removes what a pipeline never runs.
#ifndef PIPELINE_CONSTANTS_GLSL
#define PIPELINE_CONSTANTS_GLSL

#include "shader_interface.h"

layout(constant_id = kSpecAlphaMode) const int pipelineAlphaMode = kAlphaOpaque;
layout(constant_id = kSpecDebugView) const int pipelineDebugView = kDebugNone;
layout(constant_id = kSpecTonemap) const int pipelineTonemap = kTonemapNeutral;
layout(constant_id = kSpecLayers) const int pipelineLayers = kLayerClearcoat | kLayerTransmission | kLayerSpecularTextures;
layout(constant_id = kSpecEnvironmentMap) const int pipelineEnvironmentMap = kEnvironmentCube;

bool pipelineHas(int layer) { return (pipelineLayers & layer) != 0; }

#endif
