// Sphere and dual-paraboloid maps: where a direction (in the map's frame,
// FrameUniforms::environmentFrame) lies in the map, and back. Both take
// texture coordinates p in [-1, 1]^2 (uv = p / 2 + 1/2).
//   Sphere (the classic, view-aligned one): p is the xy of the normal of a
//   mirror ball that reflects a ray along -Z into d; d = +Z (straight back
//   toward the viewer) at the centre, d = -Z (behind the ball) all round
//   the rim: the singularity.
//   Paraboloid: p = d.xy / (1 + d.z) on the +Z hemisphere (layer 0); the -Z
//   one (layer 1) mirrored in x so that neither image is mirrored.
#ifndef ENVIRONMENT_MAPS_GLSL
#define ENVIRONMENT_MAPS_GLSL

#include "shader_interface.h"

// uv and layer of direction d (unit).
vec3 environmentMapCoordinates(int kind, vec3 d) {
    if (kind == kEnvironmentSphere) {
        float m = sqrt(d.x * d.x + d.y * d.y + (d.z + 1.0) * (d.z + 1.0));
        return vec3(d.xy / max(m, 1e-8) * 0.5 + 0.5, 0.0);
    }
    if (d.z >= 0.0) return vec3(d.xy / (1.0 + d.z) * 0.5 + 0.5, 0.0);
    return vec3(vec2(-d.x, d.y) / (1.0 - d.z) * 0.5 + 0.5, 1.0);
}

// The direction at p of `layer`. Past a sphere map's rim, the rim's; past a
// paraboloid's, the paraboloid goes on into the other hemisphere, so that
// filtering across the rim blends what lies beyond it.
vec3 environmentMapDirection(int kind, vec2 p, int layer) {
    if (kind == kEnvironmentSphere) {
        float r2 = dot(p, p);
        if (r2 > 1.0) p /= sqrt(r2);
        vec3 n = vec3(p, sqrt(max(0.0, 1.0 - dot(p, p))));
        return vec3(0.0, 0.0, -1.0) + 2.0 * n.z * n;  // reflect(-Z, n)
    }
    float r2 = dot(p, p);
    vec3 d = vec3(2.0 * p, 1.0 - r2) / (1.0 + r2);
    return layer == 0 ? d : vec3(-d.x, d.y, -d.z);
}

#endif
