// KHR_materials_unlit, _ior, _specular, _transmission and _clearcoat: the
// radiance at a pixel of a plane, from the extensions' formulas.

#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "analytic_scenes.h"
#include "reflect/scene/camera.h"
#include "reflect/upload/gpu_scene.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

constexpr float kPi = 3.14159265358979f;

// Only what the scene's light delivers: no sky, no tone curve.
test::RenderRequest exactRequest() {
    test::RenderRequest r;
    r.width = r.height = 32;
    r.settings.tonemap = engine::Tonemap::None;
    r.settings.sky.intensity = 0.0f;
    return r;
}

float byteStep(float v) { return std::max(0.003f, v * 0.012f); }

// Looking straight down -Z at the origin, orthographically: the view vector
// is +Z everywhere.
engine::View frontView() {
    engine::View view = engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(1.0f, 1.0f, 0.1f, 10.0f);
    return view;
}

// Lit by nothing but the panorama whose every direction has its own
// colour (test::directionColour), size x size pixels.
test::RenderRequest panoramaRequest(uint32_t size, uint32_t panoramaWidth = 1024) {
    test::RenderRequest request = exactRequest();
    request.width = request.height = size;
    request.panorama = test::directionPanorama(panoramaWidth);
    request.settings.sky.intensity = 1.0f;
    return request;
}

// Smooth glass that reflects nothing (specularFactor 0), reading the static
// environment behind it rather than a probe's.
engine::Material clearGlass(float transmission) {
    engine::Material glass;
    glass.metallicFactor = 0.0f;
    glass.roughnessFactor = 0.0f;
    glass.specularFactor = 0.0f;
    glass.transmissionFactor = transmission;
    glass.reflective = false;
    return glass;
}

// A plane seen straight on (orthographic: the view vector is the normal
// everywhere), lit at angle theta by irradiance `irradiance`.
glm::vec3 renderLitPlane(const engine::Material& material, float theta, float irradiance) {
    test::SceneBuilder b;
    b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(material));
    b.addDirectionalLight({std::sin(theta), 0.0f, -std::cos(theta)}, irradiance);
    const engine::View view = frontView();
    return test::pixelLinear(test::render(b.build(), view, exactRequest()), 16, 16);
}

// The glTF dielectric of roughness 1 and base colour `base`, seen along its
// normal and lit at theta: D = 1/pi and V = 0.5 / (cos theta + 1) at the half
// vector, Fresnel F = weight * Schlick(f0, cos(theta / 2)) per channel, and
// the diffuse lobe weighted by 1 - max(F) (KHR_materials_specular).
glm::vec3 roughDielectric(glm::vec3 base, float theta, float irradiance, glm::vec3 f0, float weight) {
    const float c = std::cos(theta);
    const float x = std::pow(1.0f - std::cos(theta * 0.5f), 5.0f);
    const glm::vec3 f = weight * (f0 + (1.0f - f0) * x);
    const float diffuseWeight = 1.0f - std::max(f.x, std::max(f.y, f.z));
    return irradiance * c * (diffuseWeight * base / kPi + f / kPi * 0.5f / (c + 1.0f));
}

engine::Material roughWhite() {
    engine::Material m;
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    return m;
}

void expectColour(const glm::vec3& actual, const glm::vec3& expected, const std::string& what) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], byteStep(expected[i])) << what << " channel " << i;
}

TEST(MaterialExtensions, UnlitShowsItsBaseColourWhateverTheLight) {
    engine::Material unlit;
    unlit.baseColorFactor = {0.8f, 0.4f, 0.2f, 1.0f};
    unlit.unlit = true;
    for (float irradiance : {0.0f, 5.0f})
        expectColour(renderLitPlane(unlit, 0.3f, irradiance), {0.8f, 0.4f, 0.2f}, "unlit");
    EXPECT_VALIDATION_SILENT();
}

TEST(MaterialExtensions, IorSetsTheDielectricsFresnelAtNormalIncidence) {
    const float theta = glm::radians(40.0f);
    for (float ior : {1.5f, 1.0f, 2.4f}) {
        engine::Material m = roughWhite();
        m.ior = ior;
        const float f0 = std::pow((ior - 1.0f) / (ior + 1.0f), 2.0f);  // 0.04, 0, 0.17
        expectColour(renderLitPlane(m, theta, 2.0f), roughDielectric(glm::vec3(1.0f), theta, 2.0f, glm::vec3(f0), 1.0f),
                     "ior " + std::to_string(ior));
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(MaterialExtensions, SpecularFactorAndColourWeightTheDielectricsLobe) {
    const float theta = glm::radians(60.0f);
    engine::Material none = roughWhite();
    none.specularFactor = 0.0f;  // Lambert alone: E cos(theta) / pi
    expectColour(renderLitPlane(none, theta, 2.0f), glm::vec3(2.0f * std::cos(theta) / kPi), "specularFactor 0");
    engine::Material tinted = roughWhite();
    tinted.baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f};
    tinted.specularFactor = 0.7f;
    tinted.specularColorFactor = {2.0f, 1.0f, 0.0f};
    expectColour(renderLitPlane(tinted, theta, 2.0f),
                 roughDielectric(glm::vec3(0.5f), theta, 2.0f, glm::vec3(0.08f, 0.04f, 0.0f), 0.7f), "tinted");
    EXPECT_VALIDATION_SILENT();
}

// A 1x1 texture of one RGBA texel.
engine::Image texel(uint8_t r, uint8_t g, uint8_t b, uint8_t a) { return {"texel", 1, 1, {r, g, b, a}}; }

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// KHR_materials_specular's textures multiply its factors: the lobe's weight
// by specularTexture's alpha, f0's colour by specularColorTexture (sRGB),
// clamped to 1 after.
TEST(MaterialExtensions, SpecularTexturesMultiplyTheFactors) {
    const float theta = glm::radians(60.0f);
    test::SceneBuilder b;
    engine::Material m = roughWhite();
    m.baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f};
    m.specularFactor = 0.7f;
    m.specularColorFactor = {30.0f, 1.0f, 0.0f};  // red beyond 1 until the texture scales it
    m.specularTexture.texture = b.addTexture(texel(255, 255, 255, 128));
    m.specularColorTexture.texture = b.addTexture(texel(188, 188, 188, 255));
    b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addDirectionalLight({std::sin(theta), 0.0f, -std::cos(theta)}, 2.0f);
    const engine::View view = frontView();
    const glm::vec3 actual = test::pixelLinear(test::render(b.build(), view, exactRequest()), 16, 16);
    const float colour = srgbToLinear(188.0f / 255.0f);
    const glm::vec3 f0 = glm::min(0.04f * glm::vec3(30.0f, 1.0f, 0.0f) * colour, glm::vec3(1.0f));
    expectColour(actual, roughDielectric(glm::vec3(0.5f), theta, 2.0f, f0, 0.7f * 128.0f / 255.0f), "textured");
    EXPECT_VALIDATION_SILENT();
}

// A thin transmissive wall that reflects nothing (specularFactor 0) shows,
// at each pixel, transmission * base colour * what lies straight behind it:
// with every direction painted its own colour, the colour of the pixel's
// ray; its diffuse lobe keeps the rest.
TEST(MaterialExtensions, TransmissionShowsWhatIsBehindAThinWall) {
    const uint32_t size = 32;
    const test::RenderRequest request = panoramaRequest(size);
    const engine::View view =
        engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
    for (float transmission : {1.0f, 0.5f}) {
        test::SceneBuilder b;
        engine::Material glass = clearGlass(transmission);
        glass.baseColorFactor = {1.0f, 0.8f, 0.6f, 1.0f};
        b.addQuad({0, 0, 0}, 8.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(glass));
        b.addNoLight();
        engine::Scene scene = b.build();
        const engine::Pixels p = test::render(scene, view, request);
        for (uint32_t y = 4; y < size; y += 8)
            for (uint32_t x = 4; x < size; x += 8) {
                // The rest of the diffuse lobe takes the environment's
                // irradiance: for colour 0.5 + 0.5 d, the cosine-weighted
                // mean about n = +Z is 0.5 + n / 3 (exact in spherical
                // harmonics, which hold linear functions of d).
                const glm::vec3 base(glass.baseColorFactor);
                const glm::vec3 expected =
                    transmission * base * test::directionColour(test::pixelRay(view, x, y, size)) +
                    (1.0f - transmission) * base * (glm::vec3(0.5f) + glm::vec3(0, 0, 1) / 3.0f);
                EXPECT_LT(glm::length(test::pixelLinear(p, x, y) - expected), 0.04f)
                    << "transmission " << transmission << " at " << x << "," << y;
            }
    }
    EXPECT_VALIDATION_SILENT();
}

// KHR_materials_volume as the renderer models it: the view ray refracted
// as it enters (ior 1.5), the exit surface not traced, and
// attenuationColor ^ (d / attenuationDistance) of the light kept: at each
// pixel, the colour of the refracted ray, so filtered. (Through a real slab
// the ray would leave parallel to how it came; the ray-traced reference is
// where the model's error is to be measured.)
TEST(MaterialExtensions, VolumeReadsAlongTheRayRefractedOnEntryAndAttenuates) {
    const uint32_t size = 32;
    const test::RenderRequest request = panoramaRequest(size);
    const engine::View view =
        engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
    test::SceneBuilder b;
    engine::Material glass = clearGlass(1.0f);
    glass.thicknessFactor = 2.0f;
    glass.attenuationDistance = 4.0f;
    glass.attenuationColor = {0.25f, 1.0f, 0.64f};  // after 2 of 4: 0.5, 1, 0.8
    b.addQuad({0, 0, 0}, 8.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(glass));
    b.addNoLight();
    const engine::Pixels p = test::render(b.build(), view, request);
    const glm::vec3 absorbed(0.5f, 1.0f, 0.8f);
    for (uint32_t y = 4; y < size; y += 8)
        for (uint32_t x = 4; x < size; x += 8) {
            const glm::vec3 ray = test::pixelRay(view, x, y, size);
            const glm::vec3 expected =
                absorbed * test::directionColour(glm::refract(ray, glm::vec3(0, 0, 1), 1.0f / 1.5f));
            EXPECT_LT(glm::length(test::pixelLinear(p, x, y) - expected), 0.04f) << "at " << x << "," << y;
            // Not what a thin wall shows: toward the edges the straight ray's
            // colour is further from the pixel than the tolerance above.
            if (x == 4 || x == 28 || y == 4 || y == 28) {
                EXPECT_GT(glm::length(test::pixelLinear(p, x, y) - absorbed * test::directionColour(ray)), 0.06f)
                    << "at " << x << "," << y;
            }
        }
    EXPECT_VALIDATION_SILENT();
}

// transmissionTexture's red multiplies the factor: the same wall as one of
// that factor alone.
TEST(MaterialExtensions, TransmissionTextureMultipliesTheFactor) {
    const test::RenderRequest request = panoramaRequest(32, 256);
    const engine::View view =
        engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
    const auto render = [&](float factor, int red) {
        test::SceneBuilder b;
        engine::Material glass = clearGlass(factor);
        if (red >= 0) glass.transmissionTexture.texture = b.addTexture(texel(uint8_t(red), 0, 0, 255));
        b.addQuad({0, 0, 0}, 8.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(glass));
        b.addNoLight();
        return test::pixelLinear(test::render(b.build(), view, request), 16, 16);
    };
    const glm::vec3 textured = render(1.0f, 64), plain = render(64.0f / 255.0f, -1), opaque = render(0.0f, -1);
    expectColour(textured, plain, "transmission texture");
    EXPECT_GT(glm::length(textured - opaque), 0.05f);  // the texture does not switch it off
    EXPECT_VALIDATION_SILENT();
}

// With live probes, a transmissive wall shows the live scene behind it: a
// glowing red square behind it is seen through it, which the static
// environment alone cannot show.
TEST(MaterialExtensions, TransmissionThroughAProbeShowsTheLiveSceneBehind) {
    test::SceneBuilder b;
    engine::Material glass;
    glass.metallicFactor = 0.0f;
    glass.roughnessFactor = 0.0f;
    glass.specularFactor = 0.0f;
    glass.transmissionFactor = 1.0f;
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(glass));
    b.addQuad({0, 0, -3}, 6.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial({1, 0, 0})));
    b.addNoLight();
    const engine::View view =
        engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(30.0f), 1.0f, 0.1f, 100.0f);
    test::RenderRequest request = exactRequest();
    request.probes = engine::ProbeOptions{};
    request.probes->size = 32;
    const engine::Scene scene = b.build();
    test::FrameRenderer live(scene, request);
    ASSERT_EQ(live.scene().probeCount(), 1u);  // the transmissive wall's
    expectColour(test::pixelLinear(live.frame(view), 16, 16), {1, 0, 0}, "through the probe");
    request.settings.reflections = false;  // no probes: the (black) static environment behind
    expectColour(test::pixelLinear(test::render(scene, view, request), 16, 16), {0, 0, 0}, "without probes");
    EXPECT_VALIDATION_SILENT();
}

// KHR_materials_clearcoat's layer (f0 0.04, here of roughness 1) for a
// plane seen along +Z and lit from `toLight` by irradiance `irradiance`,
// about the layer's normal nc: D = 1/pi, V = 0.5 / (n.l + n.v) at alpha 1.
float roughCoat(glm::vec3 nc, glm::vec3 toLight, float irradiance) {
    const glm::vec3 v(0, 0, 1);
    const glm::vec3 h = glm::normalize(toLight + v);
    const float nDotL = glm::dot(nc, toLight), nDotV = glm::dot(nc, v);
    const float f = 0.04f + 0.96f * std::pow(1.0f - glm::dot(v, h), 5.0f);
    return irradiance * nDotL * f / kPi * 0.5f / (nDotL + nDotV);
}

float coatFresnel(glm::vec3 nc) { return 0.04f + 0.96f * std::pow(1.0f - nc.z, 5.0f); }

// The layer reflects its share, everything beneath is seen through 1 -
// clearcoat * F_coat(n.v): here n.v = 1, F_coat = 0.04.
TEST(MaterialExtensions, ClearcoatLaysAClearLayerOverTheMaterial) {
    const float theta = glm::radians(40.0f);
    const glm::vec3 toLight(-std::sin(theta), 0.0f, std::cos(theta));
    for (float clearcoat : {1.0f, 0.5f}) {
        engine::Material m = roughWhite();
        m.clearcoatFactor = clearcoat;
        m.clearcoatRoughnessFactor = 1.0f;
        const glm::vec3 base = roughDielectric(glm::vec3(1.0f), theta, 2.0f, glm::vec3(0.04f), 1.0f);
        const glm::vec3 expected = base * (1.0f - clearcoat * 0.04f) + clearcoat * roughCoat({0, 0, 1}, toLight, 2.0f);
        expectColour(renderLitPlane(m, theta, 2.0f), expected, "clearcoat " + std::to_string(clearcoat));
    }
    EXPECT_VALIDATION_SILENT();
}

// clearcoatNormalTexture tilts the layer alone: the base keeps its own
// (geometric) normal, the layer's lobe and Fresnel follow the map's normal.
TEST(MaterialExtensions, ClearcoatNormalTextureTiltsOnlyTheLayer) {
    const float theta = glm::radians(40.0f), tilt = glm::radians(25.0f);
    const glm::vec3 toLight(-std::sin(theta), 0.0f, std::cos(theta));
    // A 1x1 normal map: the tangent-space normal tilted toward -X (toward
    // the light), as its 8-bit texel stores it.
    const glm::vec3 wanted(-std::sin(tilt), 0.0f, std::cos(tilt));
    engine::Image map;
    map.width = map.height = 1;
    for (int c = 0; c < 3; ++c) map.rgba8.push_back(uint8_t(std::lround((wanted[c] * 0.5f + 0.5f) * 255.0f)));
    map.rgba8.push_back(255);
    glm::vec3 stored;
    for (int c = 0; c < 3; ++c) stored[c] = map.rgba8[size_t(c)] / 255.0f * 2.0f - 1.0f;
    const glm::vec3 nc = glm::normalize(stored);

    test::SceneBuilder b;
    engine::Material m = roughWhite();
    m.clearcoatFactor = 1.0f;
    m.clearcoatRoughnessFactor = 1.0f;
    m.clearcoatNormalTexture.texture = b.addTexture(map);
    b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addDirectionalLight(-toLight, 2.0f);
    const engine::View view = frontView();
    const glm::vec3 actual = test::pixelLinear(test::render(b.build(), view, exactRequest()), 16, 16);

    const glm::vec3 base = roughDielectric(glm::vec3(1.0f), theta, 2.0f, glm::vec3(0.04f), 1.0f);
    expectColour(actual, base * (1.0f - coatFresnel(nc)) + roughCoat(nc, toLight, 2.0f), "tilted clear coat");
    EXPECT_VALIDATION_SILENT();
}

// A smooth clear coat over a material that reflects nothing gets a live
// probe and mirrors the live scene: a glowing red square facing it is seen
// in it at F_coat = 0.04 (at normal incidence, a mirror's split sum is f0).
TEST(MaterialExtensions, ASmoothClearcoatMirrorsTheLiveScene) {
    test::SceneBuilder b;
    engine::Material coated = roughWhite();
    coated.baseColorFactor = {0, 0, 0, 1};
    coated.specularFactor = 0.0f;  // beneath the layer, nothing reflects
    coated.clearcoatFactor = 1.0f;
    coated.clearcoatRoughnessFactor = 0.0f;
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(coated));
    b.addQuad({0, 0, 4}, 12.0f, {0, 0, -1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial({1, 0, 0})));
    b.addNoLight();
    const engine::View view =
        engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(30.0f), 1.0f, 0.1f, 100.0f);
    test::RenderRequest request = exactRequest();
    request.probes = engine::ProbeOptions{};
    request.probes->size = 32;
    const engine::Scene scene = b.build();
    test::FrameRenderer live(scene, request);
    ASSERT_EQ(live.scene().probeCount(), 1u);  // the coated square's
    // The split-sum table gives a smooth dielectric very nearly its f0 of
    // 0.04 at normal incidence.
    const glm::vec3 reflected = test::pixelLinear(live.frame(view), 16, 16);
    EXPECT_NEAR(reflected.r, 0.04f, 0.006f);
    EXPECT_NEAR(reflected.g, 0.0f, 0.003f);
    EXPECT_NEAR(reflected.b, 0.0f, 0.003f);
    request.settings.reflections = false;
    expectColour(test::pixelLinear(test::render(scene, view, request), 16, 16), {0, 0, 0}, "without probes");
    EXPECT_VALIDATION_SILENT();
}

// The extensions' debug views store their inputs as values: the clear coat
// and its roughness, the coat's normal (the geometric one without a map),
// the transmission and the volume's thickness in world units (here a model
// scale of 2 doubles the factor).
TEST(MaterialExtensions, DebugViewsShowTheExtensionsInputs) {
    test::SceneBuilder b;
    engine::Material m = roughWhite();
    m.clearcoatFactor = 0.25f;
    m.clearcoatRoughnessFactor = 0.5f;
    m.transmissionFactor = 0.75f;
    m.thicknessFactor = 0.2f;
    m.reflective = false;
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addNoLight();
    engine::Scene scene = b.build();
    for (engine::MeshInstance& instance : scene.meshInstances)
        instance.world = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    const engine::View view = frontView();
    const auto bytes = [&](engine::DebugView debugView) {
        test::RenderRequest request = exactRequest();
        request.settings.debugView = debugView;
        return test::pixelBytes(test::render(scene, view, request), 16, 16);
    };
    const auto expectBytes = [](glm::vec3 actual, glm::vec3 expected, const char* what) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 1.0f) << what << " channel " << c;
    };
    expectBytes(bytes(engine::DebugView::Clearcoat), {64, 128, 0}, "clearcoat");
    expectBytes(bytes(engine::DebugView::ClearcoatNormal), {128, 128, 255}, "clearcoat-normal");
    expectBytes(bytes(engine::DebugView::Transmission), {191, 102, 0}, "transmission");
    EXPECT_VALIDATION_SILENT();
}

// Separate occlusion and metallic-roughness images are packed into one
// (packOcclusion) and read in one fetch: occlusion from R, roughness from
// G, metallic from B, each where its own image put it. The images are two
// texels of one value, then two of another, so that the texels sampled at
// the pixels read (left and right quarters) are exact.
TEST(MaterialExtensions, OcclusionPackedWithMetallicRoughnessReadsEachChannelFromItsOwnImage) {
    const auto image = [](const char* name, glm::u8vec4 left, glm::u8vec4 right) {
        engine::Image i{name, 4, 1, {}};
        for (glm::u8vec4 texel : {left, left, right, right})
            i.rgba8.insert(i.rgba8.end(), {texel.r, texel.g, texel.b, texel.a});
        return i;
    };
    test::SceneBuilder b;
    const int metallicRoughness = b.addTexture(image("mr", {250, 64, 192, 255}, {5, 160, 32, 255}));
    const int occlusion = b.addTexture(image("ao", {51, 0, 0, 255}, {204, 255, 255, 255}));
    engine::Material m = roughWhite();
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 1.0f;
    m.metallicRoughnessTexture.texture = metallicRoughness;
    m.occlusionTexture.texture = occlusion;
    m.occlusionStrength = 0.5f;
    m.reflective = false;
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addNoLight();
    const engine::Scene scene = b.build();
    {
        const engine::GpuScene gpu(test::sharedContext(), scene);
        EXPECT_TRUE(gpu.scene().materials[0].occlusionInMetallicRoughness);
    }
    const auto bytes = [&](engine::DebugView debugView, uint32_t x) {
        test::RenderRequest request = exactRequest();
        request.settings.debugView = debugView;
        return test::pixelBytes(test::render(scene, frontView(), request), x, 16);
    };
    const auto expectBytes = [](glm::vec3 actual, glm::vec3 expected, const char* what) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 1.0f) << what << " channel " << c;
    };
    // 1 + strength * (occlusion - 1): 0.6 and 0.9.
    expectBytes(bytes(engine::DebugView::Occlusion, 4), glm::vec3(153), "occlusion, left");
    expectBytes(bytes(engine::DebugView::Occlusion, 27), glm::vec3(229.5f), "occlusion, right");
    expectBytes(bytes(engine::DebugView::MetallicRoughness, 4), {0, 64, 192}, "metallic-roughness, left");
    expectBytes(bytes(engine::DebugView::MetallicRoughness, 27), {0, 160, 32}, "metallic-roughness, right");
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
