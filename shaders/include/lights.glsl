// KHR_lights_punctual: the radiance a light delivers to a point, with the
// extension's inverse-square, range and cone falloff. (The fragment shader
// carries the direction toward the light into the tangent frame itself.)
#ifndef LIGHTS_GLSL
#define LIGHTS_GLSL

#include "shader_interface.h"

vec3 incidentRadiance(Light light, vec3 position) {
    if (light.type == kLightDirectional) return light.radiance;
    vec3 offset = light.position - position;
    float distanceSquared = max(dot(offset, offset), 1e-8);
    float attenuation = 1.0 / distanceSquared;
    float range = light.range;
    if (range > 0.0) {
        float ratio = distanceSquared / (range * range);
        attenuation *= clamp(1.0 - ratio * ratio, 0.0, 1.0);
    }
    if (light.type == kLightSpot) {
        float cd = dot(light.direction, -offset * inversesqrt(distanceSquared));
        float cone = clamp(cd * light.spotScale + light.spotOffset, 0.0, 1.0);
        attenuation *= cone * cone;
    }
    return light.radiance * attenuation;
}

#endif
