// The environment: a cube map of linear radiance bound per draw, either the
// static one (a panorama or the sky gradient), which is also the background,
// or the live capture of an object's probe, with the room it captured. The static environment's
// irradiance comes as spherical harmonics (engine/src/environment/environment_map.cpp).
#ifndef ENVIRONMENT_GLSL
#define ENVIRONMENT_GLSL

#include "draw.glsl"
#include "environment_maps.glsl"
#include "frame.glsl"
#include "pipeline_constants.glsl"

// Linear radiance, with mip chains: the cube map, or with sphere and
// paraboloid maps (pipelineEnvironmentMap) what was resampled from it.
layout(set = kEnvironmentSet, binding = kEnvironmentBinding) uniform samplerCube environmentMap;
layout(set = kEnvironmentSet, binding = kEnvironmentAtlasBinding) uniform sampler2DArray environmentAtlas;

// Radiance arriving from `direction`, blurred as much as `roughness` asks:
// as much as level roughness * 8 of a 256-texel cube (0: the sharpest, 1: a
// single texel a face), whatever this cube's size, so that a surface looks
// the same through a probe of any size or the static environment. A map's
// levels blur as its cube's (environment_resample.comp), by its own size.
vec3 environmentRadiance(vec3 direction, float roughness) {
    if (pipelineEnvironmentMap == kEnvironmentCube) {
        float lastLevel = float(textureQueryLevels(environmentMap) - 1);
        float lod = roughness * 8.0 + log2(float(textureSize(environmentMap, 0).x)) - 8.0;
        // Levels sharper than a probe's coarse captures hold older ones.
        float sharpest =
            pipelineReflectsProbe != 0 && draw.probe >= 0 ? frame.probeBoxes[draw.probe].sharpestLevel : 0.0;
        return textureLod(environmentMap, direction, clamp(lod, sharpest, lastLevel)).rgb * draw.environmentScale;
    }
    float lastLevel = float(textureQueryLevels(environmentAtlas) - 1);
    float lod = roughness * 8.0 + log2(float(textureSize(environmentAtlas, 0).x)) - 8.0;
    vec3 d = normalize(mat3(frame.environmentFrame) * direction);
    vec3 coordinates = environmentMapCoordinates(pipelineEnvironmentMap, d);
    return textureLod(environmentAtlas, coordinates, clamp(lod, 0.0, lastLevel)).rgb * draw.environmentScale;
}

// The direction to read the bound cube along for the ray from `position`
// along `direction`. A probe with a box (parallax correction) is read toward
// where the ray leaves the box, as its centre sees that point, so that a wall
// shows where the ray meets it; anything else is read along the ray, as if
// what it meets were far away.
vec3 lookupDirection(vec3 position, vec3 direction) {
    if (pipelineReflectsProbe == 0 || draw.probe < 0) return direction;
    ProbeBox box = frame.probeBoxes[draw.probe];
    if (box.bounded == 0 || any(lessThan(position, box.boxMin)) || any(greaterThan(position, box.boxMax)))
        return direction;
    // Components too small to divide by become a harmless +1e-6.
    vec3 d = mix(direction, vec3(1e-6), lessThan(abs(direction), vec3(1e-6)));
    vec3 exits = max((box.boxMax - position) / d, (box.boxMin - position) / d);
    float t = min(min(exits.x, exits.y), exits.z);
    // (position + d t - centre) / t: the same direction, finite even toward
    // open sides, where t is near 1e30 and the point itself would overflow.
    return d + (position - box.centre) / t;
}

// Cosine-convolved environment divided by pi: the diffuse light a surface
// facing n receives, as the radiance of a white Lambertian surface.
vec3 irradiance(vec3 n) {
    vec3 r = frame.irradianceSH[0].rgb;
    r += frame.irradianceSH[1].rgb * n.y;
    r += frame.irradianceSH[2].rgb * n.z;
    r += frame.irradianceSH[3].rgb * n.x;
    r += frame.irradianceSH[4].rgb * (n.x * n.y);
    r += frame.irradianceSH[5].rgb * (n.y * n.z);
    r += frame.irradianceSH[6].rgb * (3.0 * n.z * n.z - 1.0);
    r += frame.irradianceSH[7].rgb * (n.x * n.z);
    r += frame.irradianceSH[8].rgb * (n.x * n.x - n.y * n.y);
    return max(r, vec3(0.0)) * frame.irradianceScale;
}

#endif
