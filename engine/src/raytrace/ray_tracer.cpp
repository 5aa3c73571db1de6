#include "reflect/raytrace/ray_tracer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "base/lobe_sampling.h"
#include "passes/frame_uniforms.h"
#include "raytrace/traced_scene.h"
#include "raytrace/traced_shading.h"
#include "raytrace/traced_textures.h"
#include "reflect/base/error.h"

namespace engine {
namespace {

using trace::HitPoint;
using trace::Surface;
using trace::SurfacePoint;

// PCG32 (O'Neill): small, fast, and good enough for sampling.
class Random {
public:
    Random(uint64_t seed, uint64_t stream) : increment_((stream << 1u) | 1u) {
        next();
        state_ += seed;
        next();
    }
    uint32_t next() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ull + increment_;
        const auto xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        const auto rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
    }
    float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)

private:
    uint64_t state_ = 0;
    uint64_t increment_;
};

// Past this many blended or transmissive layers in a row, a ray stops.
constexpr uint32_t kMaxLayers = 32;

class Tracer {
public:
    Tracer(const trace::TracedScene& traced, const gpu::FrameUniforms& frame, const CubeFaces& environment,
           float environmentScale, const RenderSettings& settings, uint32_t bounces)
        : traced_(traced),
          scene_(traced.scene()),
          frame_(frame),
          environment_(environment),
          environmentScale_(environmentScale),
          normalMaps_(settings.normalMaps),
          tonemap_(int(settings.tonemap)),
          bounces_(bounces) {}

    // The display-linear colour along a camera ray, blended surfaces over
    // what is behind them after the display transform, as the raster path
    // blends into its target.
    glm::vec3 display(const glm::vec3& origin, const glm::vec3& direction, Random& random, uint32_t layers = 0) const {
        HitPoint hit;
        if (!traced_.intersect(origin, direction, 0.0f, false, hit)) return toDisplay(environment(direction));
        const glm::vec3 surface = toDisplay(shade(hit, direction, 0, random, layers));
        const float alpha = blendAlpha(hit);
        if (alpha >= 1.0f || layers >= kMaxLayers) return surface;
        const glm::vec3 behind = display(offset(hit, direction), direction, random, layers + 1);
        return alpha * surface + (1.0f - alpha) * behind;
    }

private:
    glm::vec3 toDisplay(const glm::vec3& radiance) const {
        return trace::displayTransform(radiance, frame_.exposure, tonemap_);
    }

    glm::vec3 environment(const glm::vec3& direction) const {
        return trace::sampleCube(environment_, direction) * environmentScale_;
    }

    float blendAlpha(const HitPoint& hit) const {
        const Material& material = *hit.primitive->material;
        if (material.alphaMode != AlphaMode::Blend) return 1.0f;
        return std::clamp(trace::baseAlpha(scene_, *hit.primitive, hit.uv0, hit.uv1, hit.color.a), 0.0f, 1.0f);
    }

    // One of the lobes with a share, picked with probability share / sum:
    // its factor is the inverse of that chance, the others' 0.
    static std::array<float, 3> pickOne(const std::array<float, 3>& shares, Random& random) {
        const float sum = shares[0] + shares[1] + shares[2];
        std::array<float, 3> scale = {0.0f, 0.0f, 0.0f};
        if (!(sum > 0.0f)) return scale;
        float u = random.uniform() * sum;
        for (size_t i = 0; i < shares.size(); ++i) {
            if (shares[i] <= 0.0f) continue;
            if (u < shares[i] || i == shares.size() - 1) {
                scale[i] = sum / shares[i];
                return scale;
            }
            u -= shares[i];
        }
        return scale;
    }

    // A point just off the surface, on the side `direction` leaves toward.
    static glm::vec3 offset(const HitPoint& hit, const glm::vec3& direction) {
        const float scale = 2e-5f * (1.0f + trace::maxComponent(glm::abs(hit.position)));
        return hit.position + hit.faceNormal * (glm::dot(hit.faceNormal, direction) >= 0.0f ? scale : -scale);
    }

    // Scene-linear radiance arriving along a secondary ray, a blended
    // surface over what is behind it.
    glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& direction, uint32_t depth, Random& random,
                       uint32_t layers = 0) const {
        HitPoint hit;
        if (!traced_.intersect(origin, direction, 0.0f, false, hit)) return environment(direction);
        // A blended surface, or what is behind it, by the chance alpha: one
        // path, however many layers.
        const float alpha = blendAlpha(hit);
        if (alpha >= 1.0f || layers >= kMaxLayers || random.uniform() < alpha)
            return shade(hit, direction, depth, random, layers);
        return radiance(offset(hit, direction), direction, depth, random, layers + 1);
    }

    // One sample of the light a GGX lobe about n (of roughness alpha, with
    // Fresnel f0 to f90) reflects toward v: the lobe importance-sampled,
    // the sampled ray traced (past the last bounce, the environment read).
    glm::vec3 reflection(const HitPoint& hit, const glm::vec3& n, const glm::vec3& v, float alpha, const glm::vec3& f0,
                         const glm::vec3& f90, uint32_t depth, Random& random) const {
        const float u1 = random.uniform(), u2 = random.uniform();
        const float phi = 2.0f * trace::kPi * u1;
        const float cosTheta = std::sqrt((1.0f - u2) / (1.0f + (alpha * alpha - 1.0f) * u2));
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const glm::vec3 h = basisAround(n) * glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
        const float vDotH = glm::dot(v, h);
        const glm::vec3 l = 2.0f * vDotH * h - v;
        const float nDotL = glm::dot(n, l);
        const float nDotH = glm::dot(n, h);
        if (nDotL <= 0.0f || vDotH <= 0.0f || nDotH <= 0.0f) return glm::vec3(0.0f);
        const float nDotV = std::clamp(glm::dot(n, v), 1e-4f, 1.0f);
        const float x = 1.0f - vDotH, x5 = x * x * x * x * x;
        const glm::vec3 fresnel = f0 + (f90 - f0) * x5;
        // f * cos / pdf, with pdf = D * nDotH / (4 vDotH).
        const glm::vec3 weight =
            fresnel * (trace::visibilitySmithGgx(nDotL, nDotV, alpha) * 4.0f * nDotL * vDotH / nDotH);
        const glm::vec3 arriving = depth >= bounces_ ? environment(l) : radiance(offset(hit, l), l, depth + 1, random);
        return arriving * weight;
    }

    // What a transmissive surface lets through along `direction`: straight
    // on through a thin wall; into a volume bent by its ior, then out of its
    // far side, attenuated by Beer's law over the distance inside.
    glm::vec3 transmitted(const HitPoint& hit, const glm::vec3& direction, const glm::vec3& nWorld, uint32_t depth,
                          Random& random, uint32_t layers) const {
        const gpu::MaterialUniforms& m = hit.primitive->uniforms;
        if (layers >= kMaxLayers) return glm::vec3(0.0f);
        if (m.thickness <= 0.0f) return radiance(offset(hit, direction), direction, depth, random, layers + 1);
        const float ior = m.ior == 0.0f ? 1e6f : std::max(m.ior, 1.0f);
        glm::vec3 inside = glm::refract(direction, nWorld, 1.0f / ior);
        if (glm::dot(inside, inside) == 0.0f) inside = direction;
        inside = glm::normalize(inside);
        glm::vec3 origin = offset(hit, inside);
        glm::vec3 absorbed(1.0f);
        for (uint32_t step = depth; step <= bounces_; ++step) {
            HitPoint exit;
            if (!traced_.intersect(origin, inside, 0.0f, true, exit)) return environment(inside) * absorbed;
            absorbed *= glm::pow(m.attenuationPerUnit, glm::vec3(exit.distance));
            // The surface's outward normal, turned against the ray inside.
            const glm::vec3 outward = glm::dot(exit.normal, inside) > 0.0f ? exit.normal : -exit.normal;
            const glm::vec3 out = glm::refract(inside, -outward, ior);
            if (glm::dot(out, out) > 0.0f) {
                const glm::vec3 leaving = glm::normalize(out);
                return radiance(offset(exit, leaving), leaving, step, random, layers + 1) * absorbed;
            }
            // Total internal reflection: on inside.
            inside = glm::reflect(inside, -outward);
            origin = offset(exit, inside);
        }
        return environment(inside) * absorbed;
    }

    // mesh.frag, with its environment lookups traced.
    glm::vec3 shade(const HitPoint& hit, const glm::vec3& direction, uint32_t depth, Random& random,
                    uint32_t layers) const {
        const Material& material = *hit.primitive->material;
        const glm::mat3 worldFrame = trace::tangentFrame(hit);
        const glm::mat3 toTangent = glm::transpose(worldFrame);
        const bool backFace = material.doubleSided && !hit.frontFacing;
        const Surface s = trace::evaluateSurface(scene_, hit, worldFrame, backFace, normalMaps_);
        if (material.unlit) return glm::vec3(s.baseColor);

        SurfacePoint sp;
        const glm::vec3 dielectricBase = glm::vec3(s.baseColor) * (1.0f - s.metallic);
        sp.diffuseColor = dielectricBase * (1.0f - s.transmission);
        sp.baseColor = glm::vec3(s.baseColor);
        sp.metallic = s.metallic;
        sp.dielectricF0 = s.dielectricF0;
        sp.specularWeight = s.specularWeight;
        sp.f0 = glm::mix(s.dielectricF0 * s.specularWeight, glm::vec3(s.baseColor), s.metallic);
        sp.roughness = s.roughness;
        sp.alpha = s.roughness * s.roughness;

        const glm::vec3 n = s.tangentNormal;
        const glm::vec3 v = glm::normalize(toTangent * -direction);
        glm::vec3 color(0.0f);
        for (int i = 0; i < frame_.lightCount; ++i) {
            const gpu::Light& light = frame_.lights[i];
            const glm::vec3 l = glm::normalize(toTangent * trace::towardLight(light, hit.position));
            color += trace::shadePunctual(sp, n, v, l, trace::incidentRadiance(light, hit.position));
        }

        const glm::vec3 nWorld = s.normal;
        const glm::vec3 vWorld = worldFrame * v;
        const float nDotV = std::clamp(glm::dot(n, v), 1e-4f, 1.0f);
        const glm::vec2 brdf = trace::environmentBrdf(nDotV, s.roughness);
        const float f90 = glm::mix(sp.specularWeight, 1.0f, sp.metallic);
        const float unreflected = 1.0f - sp.specularWeight * trace::maxComponent(s.dielectricF0 * brdf.x + brdf.y);
        const glm::vec3 transmittedWeight = dielectricBase * s.transmission * unreflected;

        const glm::vec3 nc = s.clearcoatNormal;
        const float ncDotV = std::clamp(glm::dot(nc, vWorld), 1e-4f, 1.0f);
        const float coatAlpha = s.clearcoatRoughness * s.clearcoatRoughness;
        const glm::vec2 coatBrdf = trace::environmentBrdf(ncDotV, s.clearcoatRoughness);
        const float coatFresnel = trace::fresnelSchlick(glm::vec3(0.04f), ncDotV).x;
        const float beneath = 1.0f - s.clearcoat * coatFresnel;  // what the coat lets through

        // The traced lobes, each with about the share of the colour it
        // carries. The camera's first hit traces every lobe; below it one is
        // picked by its share (and weighted by its inverse chance), so that a
        // path does not branch into every lobe at every hit.
        const std::array<float, 3> shares = {trace::maxComponent(sp.f0 * brdf.x + f90 * brdf.y) * s.occlusion * beneath,
                                             trace::maxComponent(transmittedWeight) * s.occlusion * beneath,
                                             s.clearcoat * (0.04f * coatBrdf.x + coatBrdf.y) * s.occlusion};
        std::array<float, 3> scale = {float(shares[0] > 0.0f), float(shares[1] > 0.0f), float(shares[2] > 0.0f)};
        if (depth > 0 || layers > 0) scale = pickOne(shares, random);

        glm::vec3 ambient = sp.diffuseColor * unreflected * trace::irradiance(frame_, nWorld);
        if (scale[0] > 0.0f)
            ambient += reflection(hit, nWorld, vWorld, sp.alpha, sp.f0, glm::vec3(f90), depth, random) * scale[0];
        if (scale[1] > 0.0f)
            ambient += transmittedWeight * transmitted(hit, direction, nWorld, depth, random, layers) * scale[1];
        color += ambient * s.occlusion;
        color += s.emissive;

        if (s.clearcoat > 0.0f) {
            glm::vec3 coat(0.0f);
            for (int i = 0; i < frame_.lightCount; ++i) {
                const gpu::Light& light = frame_.lights[i];
                coat += trace::shadeClearcoat(nc, vWorld, glm::normalize(trace::towardLight(light, hit.position)),
                                              coatAlpha, trace::incidentRadiance(light, hit.position));
            }
            if (scale[2] > 0.0f)
                coat += reflection(hit, nc, vWorld, coatAlpha, glm::vec3(0.04f), glm::vec3(1.0f), depth, random) *
                        s.occlusion * scale[2];
            color = color * beneath + s.clearcoat * coat;
        }
        return color;
    }

    const trace::TracedScene& traced_;
    const Scene& scene_;
    const gpu::FrameUniforms& frame_;
    const CubeFaces& environment_;
    float environmentScale_;
    bool normalMaps_;
    int tonemap_;  // gpu::kTonemap*
    uint32_t bounces_;
};

uint8_t srgbByte(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float encoded = c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(encoded * 255.0f));
}

}  // namespace

Pixels rayTrace(const Scene& scene, const View& view, const RenderSettings& settings, const CubeFaces& environment,
                const RayTraceOptions& options) {
    if (options.width == 0 || options.height == 0 || options.samplesPerPixel == 0)
        throw Error("the ray tracer needs a size and at least one sample per pixel");
    const trace::TracedScene traced(scene);
    const std::array<glm::vec3, 9> irradiance = irradianceCoefficients(environment);
    const float environmentScale = settings.environment ? settings.sky.intensity : 0.0f;
    const gpu::FrameUniforms frame =
        frameUniforms(scene, view, view, settings, EnvironmentLight{&irradiance, environmentScale}, false);
    static_assert(int(Tonemap::Neutral) == gpu::kTonemapNeutral && int(Tonemap::Aces) == gpu::kTonemapAces &&
                  int(Tonemap::None) == gpu::kTonemapNone);
    const Tracer tracer(traced, frame, environment, environmentScale, settings, options.bounces);

    const glm::mat4 inverseViewProjection = glm::inverse(view.projection * view.view);
    const auto unproject = [&](glm::vec2 ndc, float depth) {
        const glm::vec4 p = inverseViewProjection * glm::vec4(ndc, depth, 1.0f);
        return glm::vec3(p) / p.w;
    };
    const uint32_t grid = uint32_t(std::floor(std::sqrt(double(options.samplesPerPixel))));

    Pixels pixels;
    pixels.width = options.width;
    pixels.height = options.height;
    pixels.rgba.assign(size_t(options.width) * options.height * 4, 255);
    std::atomic<uint32_t> nextRow{0}, rowsDone{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    std::atomic<bool> failed{false};
    const auto work = [&] {
        try {
            for (uint32_t y = nextRow++; y < options.height; y = nextRow++) {
                for (uint32_t x = 0; x < options.width; ++x) {
                    Random random(options.seed, uint64_t(y) * options.width + x);
                    glm::vec3 sum(0.0f);
                    for (uint32_t i = 0; i < options.samplesPerPixel; ++i) {
                        // Stratified: the first grid x grid samples one in each cell
                        // over the pixel, any more anywhere in it.
                        const bool inGrid = i < grid * grid;
                        const float sx =
                            ((inGrid ? float(i % grid) : 0.0f) + random.uniform()) / (inGrid ? float(grid) : 1.0f);
                        const float sy =
                            ((inGrid ? float(i / grid) : 0.0f) + random.uniform()) / (inGrid ? float(grid) : 1.0f);
                        const glm::vec2 ndc((float(x) + sx) / float(options.width) * 2.0f - 1.0f,
                                            (float(y) + sy) / float(options.height) * 2.0f - 1.0f);
                        const glm::vec3 nearPoint = unproject(ndc, 1.0f);
                        const glm::vec3 direction = glm::normalize(unproject(ndc, 0.5f) - nearPoint);
                        sum += tracer.display(nearPoint, direction, random);
                    }
                    const glm::vec3 average = sum / float(options.samplesPerPixel);
                    uint8_t* p = &pixels.rgba[(size_t(y) * options.width + x) * 4];
                    for (int c = 0; c < 3; ++c) p[c] = srgbByte(average[c]);
                }
                ++rowsDone;
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(failureMutex);
            if (!failure) failure = std::current_exception();
            failed = true;
            nextRow = options.height;
        }
    };
    const uint32_t threads =
        std::clamp(options.threads ? options.threads : std::thread::hardware_concurrency(), 1u, 256u);
    {
        // jthreads: however this scope is left, the workers are joined first.
        std::vector<std::jthread> workers;
        for (uint32_t t = 0; t < threads; ++t) workers.emplace_back(work);
        while (rowsDone < options.height && !failed) {
            if (options.progress) options.progress(double(rowsDone) / options.height);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
    if (failure) std::rethrow_exception(failure);
    if (options.progress) options.progress(1.0);
    return pixels;
}

}  // namespace engine
