#version 460
#extension GL_GOOGLE_include_directive : require
#include "environment.glsl"
#include "environment_maps.glsl"
#include "frame.glsl"
#include "pipeline_constants.glsl"
#include "tonemap.glsl"

// A pipeline of its own fills paraboloid hemispheres, so that the main
// pass's background (lavapipe runs both sides of a branch) is one lookup.
layout(constant_id = kSpecHemisphere) const int pipelineHemisphere = 0;

layout(location = 0) in vec2 inNdc;
layout(location = 1) in vec3 inDirection;
layout(location = 0) out vec4 outColor;

void main() {
    // A paraboloid hemisphere's pixel lies at map coordinates inNdc.
    vec3 direction = pipelineHemisphere != 0
                         ? transpose(mat3(frame.view)) * environmentMapDirection(kEnvironmentParaboloid, inNdc, 0)
                         : inDirection;
    // The cube, whatever reflections read: a sphere map's singularity lies
    // straight ahead of the camera, where most of the background is.
    vec3 radiance = textureLod(environmentMap, direction, 0.0).rgb * draw.environmentScale;
    outColor = vec4(displayTransform(radiance, frame.exposure, pipelineTonemap), 1.0);
}
