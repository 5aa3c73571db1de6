// Renders whose expected pixels follow from geometry and the BRDF alone.

#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "reflect/scene/camera.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

constexpr float kPi = 3.14159265358979f;

// Only what the scene emits or its lights deliver: no sky, no tone curve.
test::RenderRequest exactRequest(uint32_t size = 64) {
    test::RenderRequest r;
    r.width = r.height = size;
    r.settings.tonemap = engine::Tonemap::None;
    r.settings.sky.intensity = 0.0f;
    return r;
}

// The mean pixel-centre position of the pixels whose red exceeds one half
// (an emissive marker on black); none when there are none.
std::optional<glm::dvec2> brightCentroid(const engine::Pixels& p) {
    glm::dvec2 sum(0.0);
    double n = 0;
    for (uint32_t y = 0; y < p.height; ++y)
        for (uint32_t x = 0; x < p.width; ++x)
            if (test::pixelLinear(p, x, y).r > 0.5f) {
                sum += glm::dvec2(x + 0.5, y + 0.5);
                ++n;
            }
    if (n == 0) return std::nullopt;
    return sum / n;
}

// One sRGB byte step near value v, in linear units: the tolerance of a read-back pixel.
float byteStep(float v) { return std::max(0.003f, v * 0.012f); }

// Looking down -Z at the origin from (0,0,2) with a 90 degree field of view:
// the plane z = 0 spans [-2,2] in both axes, so a unit square covers the
// middle half of the frame.
engine::View frontView(float aspect = 1.0f) {
    return engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), aspect, 0.1f, 100.0f);
}

TEST(AnalyticRender, EmissiveQuadFillsItsFootprintWithItsColour) {
    test::SceneBuilder b;
    const glm::vec3 emission(1.0f, 0.5f, 0.25f);
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial(emission)));
    b.addNoLight();
    engine::Pixels p = test::render(b.build(), frontView(), exactRequest(64));
    // The quad covers pixels [16, 48) in x and y.
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            bool inside = x >= 17 && x < 47 && y >= 17 && y < 47;
            bool outside = x < 15 || x >= 49 || y < 15 || y >= 49;
            glm::vec3 c = test::pixelLinear(p, x, y);
            if (inside) {
                for (int i = 0; i < 3; ++i) ASSERT_NEAR(c[i], emission[i], byteStep(emission[i])) << x << "," << y;
            }
            if (outside) {
                ASSERT_EQ(c, glm::vec3(0.0f)) << x << "," << y;
            }
        }
    EXPECT_VALIDATION_SILENT();
}

// The glTF BRDF for a white dielectric with roughness 1, seen along its
// normal, lit at angle theta: D = 1/pi, V = 0.5 / (cos theta + 1), and
// Fresnel at the half vector, with the diffuse lobe weighted by (1 - F).
float whiteRoughRadiance(float theta, float irradiance) {
    float c = std::cos(theta);
    float f = 0.04f + 0.96f * std::pow(1.0f - std::cos(theta * 0.5f), 5.0f);
    return irradiance * c * ((1.0f - f) / kPi + f / kPi * 0.5f / (c + 1.0f));
}

TEST(AnalyticRender, LambertPlaneFollowsTheCosineLaw) {
    for (float degrees : {0.0f, 30.0f, 45.0f, 60.0f, 75.0f}) {
        test::SceneBuilder b;
        engine::Material white;
        white.metallicFactor = 0.0f;
        white.roughnessFactor = 1.0f;
        b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(white));
        const float theta = glm::radians(degrees);
        const float irradiance = 2.0f;
        b.addDirectionalLight({std::sin(theta), 0.0f, -std::cos(theta)}, irradiance);
        // An orthographic view keeps the view vector equal to the normal everywhere.
        engine::View view = frontView();
        view.perspective = false;
        view.projection = engine::orthographicReverseZ(1.0f, 1.0f, 0.1f, 10.0f);
        engine::Pixels p = test::render(b.build(), view, exactRequest(32));
        const float expected = whiteRoughRadiance(theta, irradiance);
        glm::vec3 c = test::pixelLinear(p, 16, 16);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected, byteStep(expected)) << degrees << " degrees";
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, PointLightFallsOffWithTheInverseSquare) {
    // A point light at height h over a rough white plane: irradiance at the
    // foot point is I / h^2, and at horizontal distance d it is
    // I h / (h^2 + d^2)^(3/2).
    test::SceneBuilder b;
    engine::Material white;
    white.metallicFactor = 0.0f;
    b.addQuad({0, 0, 0}, 8.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(white));
    const float h = 1.0f, intensity = 1.5f;
    b.addPointLight({0, 0, h}, intensity);
    engine::View view = frontView();
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(2.0f, 2.0f, 0.1f, 10.0f);  // the frame spans [-2,2]
    engine::Pixels p = test::render(b.build(), view, exactRequest(64));
    for (uint32_t x : {32u, 40u, 48u}) {
        float dx = (x + 0.5f) / 64.0f * 4.0f - 2.0f, dy = 2.0f - 31.5f / 64.0f * 4.0f;
        float d = std::sqrt(dx * dx + dy * dy);
        float theta = std::atan2(d, h);
        float irradianceNormal = intensity / (h * h + d * d);  // I / r^2, before the cosine
        // whiteRoughRadiance puts the cosine in, for a light at angle theta.
        float expected = whiteRoughRadiance(theta, irradianceNormal);
        glm::vec3 c = test::pixelLinear(p, x, 31);
        EXPECT_NEAR(c.g, expected, byteStep(expected) + 0.002f) << "d = " << d;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, CameraPutsAKnownPointAtAKnownPixel) {
    // Eye at (0,0,5), 90 degrees: tan(45) = 1, so (1, 1, 0) projects to
    // NDC (0.2 / aspect, -0.2) (Vulkan's y points down).
    test::SceneBuilder b;
    b.addQuad({1, 1, 0}, 0.4f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial(glm::vec3(1.0f))));
    b.addNoLight();
    const uint32_t w = 200, h = 100;
    engine::View view = engine::viewLookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), float(w) / h);
    test::RenderRequest request = exactRequest();
    request.width = w;
    request.height = h;
    engine::Pixels p = test::render(b.build(), view, request);
    const std::optional<glm::dvec2> centre = brightCentroid(p);
    ASSERT_TRUE(centre);
    // At aspect 2 the horizontal half-extent is 2 tan(45) = 2: x NDC = 1 / (5 * 2).
    EXPECT_NEAR(centre->x, (0.1 + 1) / 2 * w, 0.25);
    EXPECT_NEAR(centre->y, (1 - 0.2) / 2 * h, 0.25);
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, SceneCameraNodeLooksDownItsLocalMinusZ) {
    // A camera at (5,0,0) turned +90 degrees about Y looks toward -X; its
    // right is world -Z. A marker at (0, 1, -1) is 5 ahead, 1 right, 1 up.
    test::SceneBuilder b;
    b.addQuad({0, 1, -1}, 0.4f, {1, 0, 0}, {0, 0, -1}, b.addMaterial(test::emissiveMaterial(glm::vec3(1.0f))));
    b.addNoLight();
    engine::Scene scene = b.build();
    engine::Camera camera;
    camera.yfov = glm::radians(90.0f);
    camera.znear = 0.1f;
    scene.cameras.push_back(camera);
    glm::mat4 world = glm::translate(glm::mat4(1.0f), {5, 0, 0}) * glm::mat4_cast(glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)));
    scene.cameraInstances.push_back({-1, 0, world});
    engine::View view = engine::viewFromSceneCamera(scene, scene.cameraInstances[0], 1.0f);
    engine::Pixels p = test::render(scene, view, exactRequest(100));
    const std::optional<glm::dvec2> centre = brightCentroid(p);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x, 60.0, 0.25);
    EXPECT_NEAR(centre->y, 40.0, 0.25);
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, OrthographicSceneCameraKeepsYmagAndFitsXToTheOutput) {
    // ymag 2 at aspect 2: the view spans [-4, 4] x [-2, 2], so (2, 1, 0)
    // lands at pixel (0.75 W, 0.25 H).
    test::SceneBuilder b;
    b.addQuad({2, 1, 0}, 0.4f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial(glm::vec3(1.0f))));
    b.addNoLight();
    engine::Scene scene = b.build();
    engine::Camera camera;
    camera.type = engine::Camera::Type::Orthographic;
    camera.xmag = 1.0f;  // ignored: the output's aspect decides the width
    camera.ymag = 2.0f;
    camera.znear = 0.1f;
    camera.zfar = 20.0f;
    scene.cameras.push_back(camera);
    scene.cameraInstances.push_back({-1, 0, glm::translate(glm::mat4(1.0f), {0, 0, 5})});
    const uint32_t w = 200, h = 100;
    engine::View view = engine::viewFromSceneCamera(scene, scene.cameraInstances[0], float(w) / h);
    test::RenderRequest request = exactRequest();
    request.width = w;
    request.height = h;
    engine::Pixels p = test::render(scene, view, request);
    const std::optional<glm::dvec2> centre = brightCentroid(p);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x, 150.0, 0.25);
    EXPECT_NEAR(centre->y, 25.0, 0.25);
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, MirroringTransformKeepsFrontFacesVisible) {
    // A single-sided quad under a node with scale -1 in x: glTF says the
    // winding turns around with the determinant, so it must still be drawn.
    test::SceneBuilder b;
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial(glm::vec3(1.0f))),
              glm::scale(glm::mat4(1.0f), {-1, 1, 1}));
    b.addNoLight();
    engine::Pixels p = test::render(b.build(), frontView(), exactRequest(32));
    EXPECT_NEAR(test::pixelLinear(p, 16, 16).r, 1.0f, 0.01f);
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, SingleSidedQuadIsCulledFromBehindAndDoubleSidedIsNot) {
    for (bool doubleSided : {false, true}) {
        test::SceneBuilder b;
        engine::Material m = test::emissiveMaterial(glm::vec3(1.0f));
        m.doubleSided = doubleSided;
        b.addQuad({0, 0, 0}, 2.0f, {0, 0, -1}, {1, 0, 0}, b.addMaterial(m));  // faces away from the camera
        b.addNoLight();
        engine::Pixels p = test::render(b.build(), frontView(), exactRequest(32));
        EXPECT_NEAR(test::pixelLinear(p, 16, 16).r, doubleSided ? 1.0f : 0.0f, 0.01f) << doubleSided;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, AlphaBlendAndMaskFollowTheMaterial) {
    struct Case {
        engine::AlphaMode mode;
        float alpha;
        float expected;  // over a black background
    };
    for (const Case& c : {Case{engine::AlphaMode::Blend, 0.5f, 0.5f}, Case{engine::AlphaMode::Blend, 0.25f, 0.25f},
                          Case{engine::AlphaMode::Mask, 0.4f, 0.0f}, Case{engine::AlphaMode::Mask, 0.6f, 1.0f},
                          Case{engine::AlphaMode::Opaque, 0.1f, 1.0f}}) {
        test::SceneBuilder b;
        engine::Material m = test::emissiveMaterial(glm::vec3(1.0f));
        m.baseColorFactor.a = c.alpha;
        m.alphaMode = c.mode;
        b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
        b.addNoLight();
        engine::Pixels p = test::render(b.build(), frontView(), exactRequest(32));
        EXPECT_NEAR(test::pixelLinear(p, 16, 16).r, c.expected, byteStep(c.expected)) << int(c.mode) << " " << c.alpha;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, SrgbTextureRoundTripsThroughTheBaseColourView) {
    // A base-colour texel stored as sRGB byte 128 is decoded to linear for
    // shading and encoded again on output: the byte comes back unchanged,
    // which fails if gamma is applied twice or not at all.
    test::SceneBuilder b;
    engine::Scene& s = b.scene();
    s.images.push_back({"grey", 2, 2, std::vector<uint8_t>(16, 128)});
    for (int i = 3; i < 16; i += 4) s.images.back().rgba8[i] = 255;
    s.textures.push_back({0, -1});
    engine::Material m;
    m.baseColorTexture.texture = 0;
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addNoLight();
    test::RenderRequest request = exactRequest(32);
    request.settings.debugView = engine::DebugView::BaseColor;
    engine::Pixels p = test::render(b.build(), frontView(), request);
    glm::vec3 bytes = test::pixelBytes(p, 16, 16);
    EXPECT_NEAR(bytes.r, 128.0f, 1.0f);
    EXPECT_NEAR(bytes.g, 128.0f, 1.0f);
    EXPECT_VALIDATION_SILENT();
}

TEST(AnalyticRender, BackgroundShowsTheSkyGradientByDirection) {
    // With an empty scene the background is the sky: looking straight up
    // shows the zenith colour, straight down the ground colour.
    engine::Scene empty;
    test::RenderRequest request = exactRequest(16);
    request.settings.sky.intensity = 1.0f;
    engine::View up = engine::viewLookAt({0, 0, 0}, {0, 1, 0}, {0, 0, -1}, glm::radians(1.0f), 1.0f, 0.1f);
    engine::View down = engine::viewLookAt({0, 0, 0}, {0, -1, 0}, {0, 0, 1}, glm::radians(1.0f), 1.0f, 0.1f);
    glm::vec3 zenith = test::pixelLinear(test::render(empty, up, request), 8, 8);
    glm::vec3 ground = test::pixelLinear(test::render(empty, down, request), 8, 8);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(zenith[i], request.settings.sky.zenith[i], byteStep(request.settings.sky.zenith[i]));
        EXPECT_NEAR(ground[i], request.settings.sky.ground[i], byteStep(request.settings.sky.ground[i]));
    }
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
