#pragma once
// The raster path's shading functions on the CPU, line for line:
// shaders/include/brdf.glsl (the glTF BRDF, the split-sum table),
// lights.glsl, environment.glsl's irradiance, tonemap.glsl and the
// material inputs of surface.glsl. The ray tracer shades with these so that
// its image differs from the raster one only where reflections do.

#include <array>

#include <glm/glm.hpp>

#include "raytrace/traced_scene.h"
#include "upload/shader_types.h"

namespace engine::trace {

inline constexpr float kPi = 3.14159265358979f;

float distributionGgx(float nDotH, float alpha);
float visibilitySmithGgx(float nDotL, float nDotV, float alpha);
glm::vec3 fresnelSchlick(const glm::vec3& f0, float vDotH);
float maxComponent(const glm::vec3& v);
glm::vec2 environmentBrdf(float nDotV, float roughness);

struct SurfacePoint {
    glm::vec3 diffuseColor, f0, baseColor;
    float metallic;
    glm::vec3 dielectricF0;
    float specularWeight, alpha, roughness;
};
glm::vec3 shadePunctual(const SurfacePoint& s, const glm::vec3& n, const glm::vec3& v, const glm::vec3& l,
                        const glm::vec3& radiance);
glm::vec3 shadeClearcoat(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l, float alpha,
                         const glm::vec3& radiance);

glm::vec3 incidentRadiance(const gpu::Light& light, const glm::vec3& position);
glm::vec3 towardLight(const gpu::Light& light, const glm::vec3& position);
// Cosine-convolved environment over pi, before its scale.
glm::vec3 irradiance(const gpu::FrameUniforms& frame, const glm::vec3& n);
glm::vec3 displayTransform(glm::vec3 color, float exposure, int tonemap);

// surface.glsl's Surface: the material at a hit.
struct Surface {
    glm::vec4 baseColor;
    float metallic, roughness, occlusion;
    glm::vec3 emissive;
    glm::vec3 tangentNormal, normal;
    float clearcoat = 0.0f, clearcoatRoughness = 0.0f;
    glm::vec3 clearcoatNormal{0.0f};
    float thickness = 0.0f;
    glm::vec3 dielectricF0;
    float specularWeight, transmission;
};
// `frame`: the hit's interpolated tangent frame, orthonormal (mesh.frag's tangentFrame()).
Surface evaluateSurface(const Scene& scene, const HitPoint& hit, const glm::mat3& frame, bool backFace,
                        bool normalMaps);
glm::mat3 tangentFrame(const HitPoint& hit);

}  // namespace engine::trace
