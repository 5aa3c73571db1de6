// The ray-traced reference (engine::rayTrace): mirrors show exactly what
// their reflected rays meet, light bounces between facing mirrors as many
// times as asked, the image depends on nothing but its inputs and seed, and
// where nothing but the environment is reflected it agrees with the raster
// path, whose shading it shares.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "analytic_scenes.h"
#include "image_compare.h"
#include "reflect/environment/environment_map.h"
#include "reflect/raytrace/ray_tracer.h"
#include "reflect/scene/packed_occlusion.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

// Straight down -Z from z = 3, orthographic over [-1, 1] x [-1, 1].
engine::View frontView() {
    engine::View view = engine::viewLookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.5f, 1.0f, 0.1f, 10.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(1.0f, 1.0f, 0.1f, 10.0f);
    return view;
}

engine::Material mirrorMaterial(float reflectance) {
    engine::Material m;
    m.baseColorFactor = glm::vec4(glm::vec3(reflectance), 1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.0f;
    return m;
}

// No environment light, no tone mapping: what is seen is what is emitted and reflected.
engine::RenderSettings darkSettings() {
    engine::RenderSettings s;
    s.tonemap = engine::Tonemap::None;
    s.sky.intensity = 0.0f;
    return s;
}

engine::CubeFaces skyCube(const engine::RenderSettings& settings) {
    engine::SkyGradient colours = settings.sky;
    colours.intensity = 1.0f;
    return engine::cubeFromSky(colours, 64);
}

engine::RayTraceOptions traceOptions(uint32_t size, uint32_t spp, uint32_t bounces) {
    engine::RayTraceOptions o;
    o.width = o.height = size;
    o.samplesPerPixel = spp;
    o.bounces = bounces;
    return o;
}

void expectColour(const engine::Pixels& p, uint32_t x, uint32_t y, const glm::vec3& expected, float tolerance,
                  const std::string& what) {
    const glm::vec3 actual = test::pixelLinear(p, x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << ", channel " << c;
}

// A mirror of reflectance `mirror` at z = 0 facing the camera, and behind
// the camera at z = 5 a square facing it that emits `emission` and is itself
// a mirror of reflectance `back`.
engine::Scene facingMirrors(float mirror, float back, const glm::vec3& emission) {
    test::SceneBuilder b;
    b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(mirrorMaterial(mirror)));
    engine::Material emitter = back > 0.0f ? mirrorMaterial(back) : test::emissiveMaterial(emission);
    emitter.emissiveFactor = emission;
    b.addQuad({0, 0, 5}, 40.0f, {0, 0, -1}, {1, 0, 0}, b.addMaterial(emitter));
    b.addNoLight();
    return b.build();
}

TEST(RayTracedReference, AMirrorShowsExactlyWhatItsReflectedRaysMeet) {
    const glm::vec3 emission(0.8f, 0.3f, 0.1f);
    const engine::Scene scene = facingMirrors(1.0f, 0.0f, emission);
    const engine::RenderSettings settings = darkSettings();
    const engine::Pixels traced =
        engine::rayTrace(scene, frontView(), settings, skyCube(settings), traceOptions(16, 4, 4));
    engine::writeImage(test::outputDir("ray_traced_mirror") / "mirror.png", traced);
    for (uint32_t y = 2; y < 16; y += 4)
        for (uint32_t x = 2; x < 16; x += 4)
            expectColour(traced, x, y, emission, 0.01f, "pixel " + std::to_string(x) + "," + std::to_string(y));
    // With no bounce the mirror reads the environment (black), not the square.
    const engine::Pixels unbounced =
        engine::rayTrace(scene, frontView(), settings, skyCube(settings), traceOptions(16, 1, 0));
    expectColour(unbounced, 8, 8, glm::vec3(0.0f), 0.004f, "without bounces");
}

TEST(RayTracedReference, LightBouncesBetweenFacingMirrorsAsOftenAsAsked) {
    // Both mirrors reflect half (f0 = 0.5 seen head on); the far one also
    // emits e. With b bounces the near mirror shows the sum of e / 2, e / 8,
    // ...: each round trip two reflections more, for as many as fit in b.
    const glm::vec3 e(0.9f, 0.6f, 0.3f);
    const engine::Scene scene = facingMirrors(0.5f, 0.5f, e);
    const engine::RenderSettings settings = darkSettings();
    for (uint32_t bounces : {1u, 2u, 3u, 4u, 7u}) {
        float expected = 0.0f, weight = 0.5f;
        for (uint32_t hit = 1; hit <= bounces; hit += 2, weight *= 0.25f) expected += weight;
        const engine::Pixels p =
            engine::rayTrace(scene, frontView(), settings, skyCube(settings), traceOptions(8, 2, bounces));
        expectColour(p, 4, 4, expected * e, 0.01f, std::to_string(bounces) + " bounce(s)");
    }
}

TEST(RayTracedReference, AMirrorSphereReflectsTheEnvironmentWhereTheReflectedRayPoints) {
    // As the raster path's analytic test (environment_tests.cpp), with the
    // tighter tolerance of an exact reflection.
    test::SceneBuilder b;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = test::sphereVertices(96, 192, indices);
    b.addMesh(vertices, indices, b.addMaterial(mirrorMaterial(1.0f)));
    b.addNoLight();
    engine::RenderSettings settings;
    settings.tonemap = engine::Tonemap::None;
    const engine::CubeFaces environment =
        engine::cubeFromPanorama(engine::radianceFromSrgb(test::directionPanorama(1024)), 256);
    const uint32_t size = 64;
    const engine::Pixels p = engine::rayTrace(b.build(), frontView(), settings, environment, traceOptions(size, 1, 4));
    engine::writeImage(test::outputDir("ray_traced_mirror_sphere") / "mirror_sphere.png", p);
    int checked = 0;
    for (uint32_t py = 4; py < size; py += 6)
        for (uint32_t px = 4; px < size; px += 6) {
            const float x = (px + 0.5f) / size * 2.0f - 1.0f, y = 1.0f - (py + 0.5f) / size * 2.0f;
            if (x * x + y * y > 0.6f) continue;
            const glm::vec3 n(x, y, std::sqrt(1.0f - x * x - y * y));
            const glm::vec3 r = 2.0f * n.z * n - glm::vec3(0, 0, 1);
            // The sample's jitter moves the normal by up to half a pixel.
            EXPECT_LT(glm::length(test::pixelLinear(p, px, py) - test::directionColour(r)), 0.03f)
                << "pixel " << px << "," << py;
            ++checked;
        }
    EXPECT_GT(checked, 40);
}

// The single-scattering albedo of the GGX lobe (height-correlated Smith,
// Fresnel 1) seen head on, by quadrature over the outgoing hemisphere:
// the integral of D(h) G2(l, v) / 4 over l, with v = n.
float directionalAlbedoHeadOn(float alpha) {
    const float a2 = alpha * alpha;
    const int steps = 20000;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) / steps * 0.5 * 3.14159265358979;
        const double nDotL = std::cos(theta);
        const double nDotH = std::cos(theta / 2.0);  // h halves the angle between v = n and l
        const double d = nDotH * nDotH * (a2 - 1.0) + 1.0;
        const double D = a2 / (3.14159265358979 * d * d);
        // Height-correlated G2 = 4 nl nv V with nv = 1.
        const double V =
            0.5 / (nDotL * std::sqrt(1.0 * (1.0 - a2) + a2) + 1.0 * std::sqrt(nDotL * nDotL * (1.0 - a2) + a2));
        const double g2 = 4.0 * nDotL * V;
        // dω_l = sin θ dθ dφ, integrated over φ.
        sum += D * g2 / 4.0 * std::sin(theta) * (0.5 * 3.14159265358979 / steps) * 2.0 * 3.14159265358979;
    }
    return float(sum);
}

TEST(RayTracedReference, AGlossyMetalInAUniformEnvironmentReflectsItsDirectionalAlbedo) {
    // A furnace: a white environment of radiance 1 and a white metal (f0 = 1)
    // of roughness 0.5 seen head on reflect the GGX lobe's albedo.
    test::SceneBuilder b;
    engine::Material metal = mirrorMaterial(1.0f);
    metal.roughnessFactor = 0.5f;
    b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(metal));
    b.addNoLight();
    engine::RenderSettings settings;
    settings.tonemap = engine::Tonemap::None;
    settings.sky = engine::SkyGradient{glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(1.0f), 1.0f};
    const engine::Pixels p =
        engine::rayTrace(b.build(), frontView(), settings, skyCube(settings), traceOptions(4, 1024, 1));
    const float albedo = directionalAlbedoHeadOn(0.25f);
    EXPECT_GT(albedo, 0.85f);
    EXPECT_LT(albedo, 0.99f);
    expectColour(p, 2, 2, glm::vec3(albedo), 0.02f, "the furnace");
}

TEST(RayTracedReference, ASingleSidedSurfaceIsSeenFromItsFrontOnly) {
    // A square facing away from the camera: single-sided it is culled (as
    // the raster path culls it), double-sided its back shows its emission.
    for (bool doubleSided : {false, true}) {
        test::SceneBuilder b;
        engine::Material m = test::emissiveMaterial(glm::vec3(0.2f, 0.7f, 0.4f));
        m.doubleSided = doubleSided;
        b.addQuad({0, 0, 0}, 4.0f, {0, 0, -1}, {1, 0, 0}, b.addMaterial(m));
        b.addNoLight();
        const engine::RenderSettings settings = darkSettings();
        const engine::Pixels p =
            engine::rayTrace(b.build(), frontView(), settings, skyCube(settings), traceOptions(8, 1, 2));
        expectColour(p, 4, 4, doubleSided ? glm::vec3(0.2f, 0.7f, 0.4f) : glm::vec3(0.0f), 0.01f,
                     doubleSided ? "double-sided" : "single-sided");
    }
}

TEST(RayTracedReference, TheImageDependsOnItsInputsAndSeedAlone) {
    test::SceneBuilder b;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = test::sphereVertices(24, 48, indices);
    engine::Material glossy = mirrorMaterial(0.9f);
    glossy.roughnessFactor = 0.4f;
    b.addMesh(vertices, indices, b.addMaterial(glossy));
    b.addQuad({0, -1, 0}, 6.0f, {0, 1, 0}, {1, 0, 0}, b.addMaterial(engine::Material{}));
    const engine::Scene scene = b.build();
    const engine::View view = engine::viewLookAt({0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f);
    const engine::RenderSettings settings;
    const engine::CubeFaces sky = skyCube(settings);
    engine::RayTraceOptions options = traceOptions(24, 3, 3);
    options.threads = 1;
    const engine::Pixels one = engine::rayTrace(scene, view, settings, sky, options);
    options.threads = 2;
    const engine::Pixels two = engine::rayTrace(scene, view, settings, sky, options);
    EXPECT_EQ(one.rgba, two.rgba);
    options.seed = 2;
    const engine::Pixels reseeded = engine::rayTrace(scene, view, settings, sky, options);
    EXPECT_NE(one.rgba, reseeded.rgba) << "a glossy sphere's samples depend on the seed";
}

TEST(RayTracedReference, WhereOnlyTheEnvironmentIsReflectedItAgreesWithTheRasterPath) {
    // A sphere alone under a light and the sky, a mirror or a matte one
    // without a specular lobe (KHR_materials_specular factor 0): the raster
    // path reads level 0 of the same cube along the same reflected rays and
    // shades the rest with the same formulas.
    engine::Material matte;
    matte.baseColorFactor = glm::vec4(0.7f, 0.4f, 0.2f, 1.0f);
    matte.metallicFactor = 0.0f;
    matte.specularFactor = 0.0f;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = test::sphereVertices(48, 96, indices);
    const std::filesystem::path dir = test::outputDir("ray_traced_against_raster");
    for (const auto& [name, material] : {std::pair{"mirror", mirrorMaterial(0.95f)}, std::pair{"matte", matte}}) {
        test::SceneBuilder b;
        b.addMesh(vertices, indices, b.addMaterial(material));
        b.addDirectionalLight(glm::normalize(glm::vec3(-1, -1, -1)), 2.0f);
        const engine::Scene scene = b.build();
        const engine::View view = engine::viewLookAt({0, 0, 3.5f}, {0, 0, 0}, {0, 1, 0}, 0.7f, 1.0f);
        test::RenderRequest request;
        request.width = request.height = 64;
        request.samples = 4;
        const engine::Pixels raster = test::render(scene, view, request);
        const engine::Pixels traced =
            engine::rayTrace(scene, view, request.settings, skyCube(request.settings), traceOptions(64, 16, 4));
        engine::writeImage(dir / (std::string(name) + "_raster.png"), raster);
        engine::writeImage(dir / (std::string(name) + "_traced.png"), traced);
        engine::Pixels diff;
        const test::ImageComparison c = test::compareImages(traced, raster, 6, &diff);
        engine::writeImage(dir / (std::string(name) + "_diff.png"), diff);
        EXPECT_TRUE(c.sizeMatches);
        // The silhouette (and a highlight a pixel wide) differs by its
        // sampling: multisampling shades once per pixel, the tracer 16 times.
        EXPECT_LT(c.differingFraction, 0.03) << name << ": see " << dir;
        EXPECT_LT(c.meanDifference, 1.0) << name << ": see " << dir;
    }
    EXPECT_VALIDATION_SILENT();
}

// The ray tracer reads a material's occlusion from wherever packOcclusion
// put it: a scene traced packed is the scene traced as loaded.
TEST(RayTracedReference, OcclusionPackedWithMetallicRoughnessTracesAsLoaded) {
    const auto image = [](const char* name, uint8_t left, uint8_t right) {
        engine::Image i{name, 4, 1, {}};
        for (uint8_t v : {left, left, right, right}) i.rgba8.insert(i.rgba8.end(), {v, v, v, 255});
        return i;
    };
    test::SceneBuilder b;
    engine::Material m;
    m.metallicFactor = 0.0f;
    m.metallicRoughnessTexture.texture = b.addTexture(image("mr", 255, 128));
    m.occlusionTexture.texture = b.addTexture(image("ao", 40, 255));
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addNoLight();
    const engine::Scene loaded = b.build();
    engine::Scene packed = loaded;
    engine::packOcclusion(packed);
    ASSERT_TRUE(packed.materials[0].occlusionInMetallicRoughness);
    engine::RenderSettings settings = darkSettings();
    settings.sky.intensity = 1.0f;  // environment light, which occlusion darkens
    const engine::Pixels expected =
        engine::rayTrace(loaded, frontView(), settings, skyCube(settings), traceOptions(16, 1, 0));
    const engine::Pixels actual =
        engine::rayTrace(packed, frontView(), settings, skyCube(settings), traceOptions(16, 1, 0));
    EXPECT_LT(test::pixelLinear(expected, 2, 8).g, 0.5f * test::pixelLinear(expected, 13, 8).g)
        << "the occlusion shows";
    EXPECT_TRUE(actual.rgba == expected.rgba);
}

}  // namespace
