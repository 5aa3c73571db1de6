#version 460
#extension GL_GOOGLE_include_directive : require
#include "environment.glsl"
#include "environment_maps.glsl"
#include "frame.glsl"
#include "pipeline_constants.glsl"
#include "tonemap.glsl"

layout(location = 0) in vec2 inNdc;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 direction;
    if (frame.paraboloidNear > 0.0) {
        // A paraboloid hemisphere's pixel lies at map coordinates inNdc.
        direction = transpose(mat3(frame.view)) * environmentMapDirection(kEnvironmentParaboloid, inNdc, 0);
    } else {
        // Two points on this pixel's ray (reverse-Z: depth 1 is the near plane).
        vec4 nearPoint = frame.inverseViewProjection * vec4(inNdc, 1.0, 1.0);
        vec4 midPoint = frame.inverseViewProjection * vec4(inNdc, 0.5, 1.0);
        direction = normalize(midPoint.xyz / midPoint.w - nearPoint.xyz / nearPoint.w);
    }
    // The cube, whatever reflections read: a sphere map's singularity lies
    // straight ahead of the camera, where most of the background is.
    vec3 radiance = textureLod(environmentMap, direction, 0.0).rgb * draw.environmentScale;
    outColor = vec4(displayTransform(radiance, frame.exposure, pipelineTonemap), 1.0);
}
