#include "passes/frame_uniforms.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/environment_atlas.h"
#include "reflect/environment/split_sum_table.h"

namespace engine {
namespace {

gpu::Light packLight(const Light& light, const glm::mat4& world) {
    gpu::Light g{};
    glm::vec3 direction = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    direction = glm::length(direction) > 0.0f ? glm::normalize(direction) : glm::vec3(0, 0, -1);
    g.position = glm::vec3(world[3]);
    g.type = light.type == Light::Type::Directional ? gpu::kLightDirectional
             : light.type == Light::Type::Point     ? gpu::kLightPoint
                                                    : gpu::kLightSpot;
    g.direction = direction;
    g.range = light.range;
    g.radiance = light.color * light.intensity;
    float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
    g.spotScale = 1.0f / std::max(0.001f, cosInner - cosOuter);
    g.spotOffset = -cosOuter * g.spotScale;
    return g;
}

}  // namespace

gpu::FrameUniforms frameUniforms(const Scene& scene, const View& view, const View& lightingView,
                                 const RenderSettings& settings, const EnvironmentLight& environment, bool capture) {
    gpu::FrameUniforms u{};
    u.view = view.view;
    u.projection = view.projection;
    u.viewProjection = view.projection * view.view;
    u.inverseViewProjection = glm::inverse(u.viewProjection);
    u.eye = view.eye;
    u.perspective = view.perspective ? 1 : 0;
    u.forward = view.forward;
    for (int i = 0; i < 9; ++i) u.irradianceSH[i] = glm::vec4((*environment.irradiance)[i], 0.0f);
    // Probes capture scene-linear radiance; exposure and tone mapping apply
    // once, in the main pass.
    u.exposure = capture ? 1.0f : std::exp2(settings.exposure);
    u.irradianceScale = environment.scale;

    uint32_t lightCount = 0;
    for (const LightInstance& li : scene.lightInstances) {
        if (lightCount == kMaxLights) break;
        u.lights[lightCount++] = packLight(scene.lights[li.light], li.world);
    }
    if (scene.lightInstances.empty()) {
        // A scene without lights gets a key light from above the viewer's
        // left shoulder, so that shapes read at once; probes see the same light.
        glm::vec3 right = glm::normalize(glm::cross(lightingView.forward, lightingView.up));
        glm::mat4 world = glm::inverse(glm::lookAt(
            glm::vec3(0.0f), lightingView.forward * 0.8f - lightingView.up * 1.0f + right * 0.6f, lightingView.up));
        Light key;
        key.intensity = 3.0f;
        u.lights[lightCount++] = packLight(key, world);
    }
    u.lightCount = int(lightCount);
    u.normalMaps = settings.normalMaps ? 1 : 0;
    // A sphere map faces the main camera in every pass, captures included.
    u.environmentFrame = environmentFrame(settings.environmentMap, lightingView.view);
    const std::vector<glm::vec2>& splitSum = splitSumTable();
    for (size_t i = 0; i < splitSum.size(); ++i) u.splitSum[i] = glm::vec4(splitSum[i], 0.0f, 0.0f);
    return u;
}

}  // namespace engine
