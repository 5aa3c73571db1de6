// The sky-gradient environment: drawn as the background and used for ambient
// light. engine/src/gpu/environment.cpp evaluates the same function on the
// CPU to project it onto spherical harmonics.
#ifndef ENVIRONMENT_GLSL
#define ENVIRONMENT_GLSL

vec3 skyRadiance(vec3 direction) {
    float y = clamp(direction.y, -1.0, 1.0);
    vec3 c = y >= 0.0 ? mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, sqrt(y))
                      : mix(frame.skyHorizon.rgb, frame.skyGround.rgb, sqrt(-y));
    return c * frame.params.y;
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
    return max(r, vec3(0.0));
}

#endif
