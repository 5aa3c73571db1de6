#include "raytrace/traced_shading.h"

#include <algorithm>
#include <cmath>

#include "raytrace/traced_textures.h"
#include "reflect/environment/split_sum_table.h"
#include "upload/material_model.h"

namespace engine::trace {

float distributionGgx(float nDotH, float alpha) {
    const float a2 = alpha * alpha;
    const float d = nDotH * nDotH * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

float visibilitySmithGgx(float nDotL, float nDotV, float alpha) {
    const float a2 = alpha * alpha;
    const float v = nDotL * std::sqrt(nDotV * nDotV * (1.0f - a2) + a2);
    const float l = nDotV * std::sqrt(nDotL * nDotL * (1.0f - a2) + a2);
    const float sum = v + l;
    return sum > 0.0f ? 0.5f / sum : 0.0f;
}

glm::vec3 fresnelSchlick(const glm::vec3& f0, float vDotH) {
    const float x = std::clamp(1.0f - vDotH, 0.0f, 1.0f);
    const float x2 = x * x;
    return f0 + (1.0f - f0) * (x2 * x2 * x);
}

float maxComponent(const glm::vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }

glm::vec2 environmentBrdf(float nDotV, float roughness) { return splitSumLookup(nDotV, roughness); }

glm::vec3 shadePunctual(const SurfacePoint& s, const glm::vec3& n, const glm::vec3& v, const glm::vec3& l,
                        const glm::vec3& radiance) {
    const float nDotL = glm::dot(n, l);
    if (nDotL <= 0.0f) return glm::vec3(0.0f);
    const float nDotV = std::max(glm::dot(n, v), 1e-4f);
    const glm::vec3 h = glm::normalize(l + v);
    const float nDotH = std::max(glm::dot(n, h), 0.0f);
    const float vDotH = std::max(glm::dot(v, h), 0.0f);
    const glm::vec3 dielectric = s.specularWeight * fresnelSchlick(s.dielectricF0, vDotH);
    const glm::vec3 metal = fresnelSchlick(s.baseColor, vDotH);
    const glm::vec3 diffuse = (1.0f - maxComponent(dielectric)) * s.diffuseColor / kPi;
    const glm::vec3 specular = glm::mix(dielectric, metal, s.metallic) * distributionGgx(nDotH, s.alpha) *
                               visibilitySmithGgx(nDotL, nDotV, s.alpha);
    return (diffuse + specular) * radiance * nDotL;
}

glm::vec3 shadeClearcoat(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l, float alpha,
                         const glm::vec3& radiance) {
    const float nDotL = glm::dot(n, l);
    if (nDotL <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 h = glm::normalize(l + v);
    const float f = fresnelSchlick(glm::vec3(0.04f), std::max(glm::dot(v, h), 0.0f)).x;
    return f * distributionGgx(std::max(glm::dot(n, h), 0.0f), alpha) *
           visibilitySmithGgx(nDotL, std::max(glm::dot(n, v), 1e-4f), alpha) * radiance * nDotL;
}

glm::vec3 incidentRadiance(const gpu::Light& light, const glm::vec3& position) {
    if (light.type == gpu::kLightDirectional) return light.radiance;
    const glm::vec3 offset = light.position - position;
    const float distanceSquared = std::max(glm::dot(offset, offset), 1e-8f);
    float attenuation = 1.0f / distanceSquared;
    if (light.range > 0.0f) {
        const float ratio = distanceSquared / (light.range * light.range);
        attenuation *= std::clamp(1.0f - ratio * ratio, 0.0f, 1.0f);
    }
    if (light.type == gpu::kLightSpot) {
        const float cd = glm::dot(light.direction, -offset / std::sqrt(distanceSquared));
        const float cone = std::clamp(cd * light.spotScale + light.spotOffset, 0.0f, 1.0f);
        attenuation *= cone * cone;
    }
    return light.radiance * attenuation;
}

glm::vec3 towardLight(const gpu::Light& light, const glm::vec3& position) {
    return light.type == gpu::kLightDirectional ? -light.direction : light.position - position;
}

glm::vec3 irradiance(const gpu::FrameUniforms& frame, const glm::vec3& n) {
    const auto sh = [&](int i) { return glm::vec3(frame.irradianceSH[i]); };
    glm::vec3 r = sh(0);
    r += sh(1) * n.y;
    r += sh(2) * n.z;
    r += sh(3) * n.x;
    r += sh(4) * (n.x * n.y);
    r += sh(5) * (n.y * n.z);
    r += sh(6) * (3.0f * n.z * n.z - 1.0f);
    r += sh(7) * (n.x * n.z);
    r += sh(8) * (n.x * n.x - n.y * n.y);
    return glm::max(r, glm::vec3(0.0f)) * frame.irradianceScale;
}

namespace {

glm::vec3 tonemapNeutral(glm::vec3 color) {
    const float startCompression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    const float x = std::min(color.r, std::min(color.g, color.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    color -= offset;
    const float peak = maxComponent(color);
    if (peak < startCompression) return color;
    const float d = 1.0f - startCompression;
    const float newPeak = 1.0f - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
    return glm::mix(color, glm::vec3(newPeak), g);
}

glm::vec3 tonemapAces(glm::vec3 x) {
    x *= 0.6f;
    return glm::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

glm::vec3 tangentNormalFromTexel(const glm::vec3& texel, float scale) {
    glm::vec3 n = texel * 2.0f - 1.0f;
    n.x *= scale;
    n.y *= scale;
    return glm::dot(n, n) > 1e-12f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

glm::vec3 displayTransform(glm::vec3 color, float exposure, int tonemap) {
    color *= exposure;
    if (tonemap == gpu::kTonemapNeutral)
        color = tonemapNeutral(color);
    else if (tonemap == gpu::kTonemapAces)
        color = tonemapAces(color);
    return glm::clamp(color, 0.0f, 1.0f);
}

glm::mat3 tangentFrame(const HitPoint& hit) {
    const glm::vec3 n = hit.normal;
    glm::vec3 t = glm::vec3(hit.tangent) - n * glm::dot(n, glm::vec3(hit.tangent));
    const glm::vec3 anyPerpendicular =
        glm::cross(n, std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f));
    t = glm::normalize(glm::dot(t, t) > 1e-12f ? t : anyPerpendicular);
    const glm::vec3 b = glm::cross(n, t) * (hit.tangent.w < 0.0f ? -1.0f : 1.0f);
    return glm::mat3(t, b, n);
}

Surface evaluateSurface(const Scene& scene, const HitPoint& hit, const glm::mat3& worldFrame, bool backFace,
                        bool normalMaps) {
    const gpu::MaterialUniforms& m = hit.primitive->uniforms;
    const auto has = [&](int slot) { return (m.textureMask & (1 << slot)) != 0; };
    const auto slots = slotTextures(*hit.primitive->material);
    // Slot `slot`'s texture at the hit, through its transform.
    const auto sample = [&](int slot, int set) {
        const glm::vec3 uv(set == 1 ? hit.uv1 : hit.uv0, 1.0f);
        const glm::vec2 transformed(glm::dot(glm::vec3(m.uvTransform[2 * slot]), uv),
                                    glm::dot(glm::vec3(m.uvTransform[2 * slot + 1]), uv));
        const SlotTexture& t = slots[size_t(slot)];
        return sampleTexture(scene, scene.textures[size_t(t.ref->texture)], transformed, t.srgb);
    };

    Surface s;
    s.baseColor = m.baseColorFactor * hit.color;
    if (has(gpu::kTexBaseColor)) s.baseColor *= sample(gpu::kTexBaseColor, m.baseColorTexCoord);
    s.metallic = m.metallic;
    s.roughness = m.roughness;
    if (has(gpu::kTexMetallicRoughness)) {
        const glm::vec4 mr = sample(gpu::kTexMetallicRoughness, m.metallicRoughnessTexCoord);
        s.roughness *= mr.g;
        s.metallic *= mr.b;
    }
    s.metallic = std::clamp(s.metallic, 0.0f, 1.0f);
    s.roughness = std::clamp(s.roughness, 0.03f, 1.0f);
    s.occlusion = 1.0f;
    if (has(gpu::kTexOcclusion))
        s.occlusion = 1.0f + m.occlusionStrength * (sample(gpu::kTexOcclusion, m.occlusionTexCoord).r - 1.0f);
    s.emissive = m.emissive;
    if (has(gpu::kTexEmissive)) s.emissive *= glm::vec3(sample(gpu::kTexEmissive, m.emissiveTexCoord));

    glm::vec3 n(0.0f, 0.0f, 1.0f);
    if (normalMaps && has(gpu::kTexNormal))
        n = tangentNormalFromTexel(glm::vec3(sample(gpu::kTexNormal, m.normalTexCoord)), m.normalScale);
    if (backFace) n = -n;
    s.tangentNormal = n;
    s.normal = glm::normalize(worldFrame * n);

    s.clearcoat = m.clearcoat;
    if (s.clearcoat > 0.0f) {
        if (has(gpu::kTexClearcoat)) s.clearcoat *= sample(gpu::kTexClearcoat, m.clearcoatTexCoord).r;
        s.clearcoatRoughness = m.clearcoatRoughness;
        if (has(gpu::kTexClearcoatRoughness))
            s.clearcoatRoughness *= sample(gpu::kTexClearcoatRoughness, m.clearcoatRoughnessTexCoord).g;
        s.clearcoatRoughness = std::clamp(s.clearcoatRoughness, 0.03f, 1.0f);
        glm::vec3 c(0.0f, 0.0f, 1.0f);
        if (normalMaps && has(gpu::kTexClearcoatNormal))
            c = tangentNormalFromTexel(glm::vec3(sample(gpu::kTexClearcoatNormal, m.clearcoatNormalTexCoord)),
                                       m.clearcoatNormalScale);
        if (backFace) c = -c;
        s.clearcoatNormal = glm::normalize(worldFrame * c);
    }

    s.specularWeight = m.specularWeight;
    s.dielectricF0 = m.dielectricF0;
    if (has(gpu::kTexSpecular)) s.specularWeight *= sample(gpu::kTexSpecular, m.specularTexCoord).a;
    if (has(gpu::kTexSpecularColor))
        s.dielectricF0 *= glm::vec3(sample(gpu::kTexSpecularColor, m.specularColorTexCoord));
    s.dielectricF0 = glm::min(s.dielectricF0, glm::vec3(1.0f));
    s.transmission = m.transmission;
    if (s.transmission > 0.0f && has(gpu::kTexTransmission))
        s.transmission *= sample(gpu::kTexTransmission, m.transmissionTexCoord).r;
    s.thickness = 0.0f;
    if (s.transmission > 0.0f && m.thickness > 0.0f) {
        s.thickness = m.thickness * hit.primitive->modelScale;
        if (has(gpu::kTexThickness)) s.thickness *= sample(gpu::kTexThickness, m.thicknessTexCoord).g;
    }
    return s;
}

}  // namespace engine::trace
