// KHR_lights_punctual: the radiance a light delivers to a point, with the
// extension's inverse-square, range and cone falloff. (The direction toward
// the light comes from the tangent-space vector the vertex shader made.)
#ifndef LIGHTS_GLSL
#define LIGHTS_GLSL

vec3 incidentRadiance(Light light, vec3 position) {
    int type = int(light.position.w);
    if (type == LIGHT_DIRECTIONAL) return light.color.rgb;
    vec3 offset = light.position.xyz - position;
    float distanceSquared = max(dot(offset, offset), 1e-8);
    float attenuation = 1.0 / distanceSquared;
    float range = light.direction.w;
    if (range > 0.0) {
        float ratio = distanceSquared / (range * range);
        attenuation *= clamp(1.0 - ratio * ratio, 0.0, 1.0);
    }
    if (type == LIGHT_SPOT) {
        float cd = dot(light.direction.xyz, -offset * inversesqrt(distanceSquared));
        float cone = clamp(cd * light.spot.x + light.spot.y, 0.0, 1.0);
        attenuation *= cone * cone;
    }
    return light.color.rgb * attenuation;
}

#endif
