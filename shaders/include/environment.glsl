// The environment: a cube map of linear radiance (a panorama, or the sky
// gradient), drawn as the background and lighting every surface; its
// irradiance comes as spherical harmonics (engine/src/gpu/environment_map.cpp).
#ifndef ENVIRONMENT_GLSL
#define ENVIRONMENT_GLSL

// Radiance arriving from `direction`, blurred as much as mip level `lod`.
vec3 environmentRadiance(vec3 direction, float lod) {
    return textureLod(environmentMap, direction, lod).rgb * frame.params.y;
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
    return max(r, vec3(0.0)) * frame.params.y;
}

#endif
