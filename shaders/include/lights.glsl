// KHR_lights_punctual: the direction toward a light and the radiance it
// delivers to a point, with the extension's range and cone falloff.
#ifndef LIGHTS_GLSL
#define LIGHTS_GLSL

vec3 incidentLight(Light light, vec3 position, out vec3 toLight) {
    int type = int(light.position.w);
    if (type == LIGHT_DIRECTIONAL) {
        toLight = -light.direction.xyz;
        return light.color.rgb;
    }
    vec3 offset = light.position.xyz - position;
    float distanceSquared = max(dot(offset, offset), 1e-8);
    toLight = offset * inversesqrt(distanceSquared);
    float attenuation = 1.0 / distanceSquared;
    float range = light.direction.w;
    if (range > 0.0) {
        float ratio = distanceSquared / (range * range);
        attenuation *= clamp(1.0 - ratio * ratio, 0.0, 1.0);
    }
    if (type == LIGHT_SPOT) {
        float cd = dot(light.direction.xyz, -toLight);
        float cone = clamp(cd * light.spot.x + light.spot.y, 0.0, 1.0);
        attenuation *= cone * cone;
    }
    return light.color.rgb * attenuation;
}

#endif
