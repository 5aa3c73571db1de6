#version 460
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "material.glsl"
#include "brdf.glsl"
#include "lights.glsl"
#include "environment.glsl"
#include "tonemap.glsl"
#include "surface.glsl"
#include "debug_views.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(location = 0) out vec4 outColor;

void main() {
    Surface s = evaluateSurface(inWorldPosition, inNormal, inTangent, inUv0, inUv1, inColor, gl_FrontFacing);

    int alphaMode = material.modes.x;
    if (alphaMode == ALPHA_MASK && s.baseColor.a < material.emissive.w) discard;
    float alpha = alphaMode == ALPHA_BLEND ? clamp(s.baseColor.a, 0.0, 1.0) : 1.0;

    vec3 v = frame.cameraPosition.w > 0.5 ? normalize(frame.cameraPosition.xyz - inWorldPosition)
                                          : -frame.cameraForward.xyz;
    vec3 n = s.normal;

    SurfacePoint sp;
    sp.diffuseColor = s.baseColor.rgb * (1.0 - s.metallic);
    sp.f0 = mix(vec3(0.04), s.baseColor.rgb, s.metallic);
    sp.roughness = s.roughness;
    sp.alpha = s.roughness * s.roughness;

    vec3 color = vec3(0.0);
    for (int i = 0; i < frame.modes.x; ++i) {
        vec3 l;
        vec3 radiance = incidentLight(frame.lights[i], inWorldPosition, l);
        color += shadePunctual(sp, n, v, l, radiance);
    }

    // Ambient light from the environment: its irradiance for diffuse; for
    // specular, the sky along the reflected ray, blurred toward the
    // irradiance as roughness grows.
    float nDotV = clamp(dot(n, v), 1e-4, 1.0);
    vec3 r = reflect(-v, n);
    vec3 specularLight = mix(skyRadiance(r), irradiance(r), s.roughness);
    vec2 brdf = environmentBrdf(nDotV, s.roughness);
    vec3 ambient = sp.diffuseColor * irradiance(n) + specularLight * (sp.f0 * brdf.x + brdf.y);
    color += ambient * s.occlusion;
    color += s.emissive;

    int debugView = frame.modes.z;
    if (debugView != 0) {
        outColor = vec4(debugColor(debugView, s, inUv0), 1.0);
        return;
    }
    outColor = vec4(displayTransform(color, frame.params.x, frame.modes.y), alpha);
}
