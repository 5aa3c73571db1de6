// Live environment probes, with expectations from ray casts on the CPU: what
// each cube face shows, what a mirror sphere shows, that captures follow a
// moving object, that a probe never sees its own object, that captures hold
// the panorama, and that normal maps disturb a mirror's reflection.

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "analytic_scenes.h"
#include "reflect/environment/cube_cross.h"
#include "reflect/environment/cube_filter.h"
#include "reflect/environment/environment_map.h"
#include "reflect/output/cube_readback.h"
#include "reflect/passes/environment_probe.h"
#include "reflect/passes/frames_in_flight.h"
#include "reflect/passes/render_target.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

struct Ball {
    glm::vec3 centre;
    float radius;
    glm::vec3 colour;  // emitted, linear
};

// The colour a ray from `origin` along `direction` meets first: a ball's, or
// the black sky's.
glm::vec3 trace(const std::vector<Ball>& balls, const glm::vec3& origin, const glm::vec3& direction) {
    const glm::vec3 d = glm::normalize(direction);
    float nearest = INFINITY;
    glm::vec3 colour(0.0f);
    for (const Ball& ball : balls) {
        const glm::vec3 oc = origin - ball.centre;
        const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - ball.radius * ball.radius;
        const float discriminant = b * b - c;
        if (discriminant < 0.0f) continue;
        const float t = -b - std::sqrt(discriminant);
        if (t > 0.0f && t < nearest) {
            nearest = t;
            colour = ball.colour;
        }
    }
    return colour;
}

// Coloured balls on the six axes, and off each axis a white marker toward
// the face's upper right (s = 0.8, t = 0.3) that a mirrored or turned face
// would move. The probe's owner sits at the origin.
std::vector<Ball> axisBalls() {
    const glm::vec3 colours[6] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.8f}, {0.1f, 0.9f, 0.1f},
                                  {0.8f, 0.1f, 0.8f}, {0.1f, 0.1f, 0.9f}, {0.9f, 0.9f, 0.1f}};
    std::vector<Ball> balls;
    for (int face = 0; face < 6; ++face) {
        balls.push_back({3.0f * engine::cubeDirection(face, 0.5f, 0.5f), 0.8f, colours[face]});
        balls.push_back({3.0f * glm::normalize(engine::cubeDirection(face, 0.8f, 0.3f)), 0.3f, glm::vec3(0.9f)});
    }
    return balls;
}

struct ProbeScene {
    test::SceneBuilder builder;
    std::vector<Ball> balls;
    std::vector<int> ballInstances;  // into Scene::meshInstances
    int owner = -1;                  // the probe's owner's instance
};

std::vector<engine::Vertex> sphere(std::vector<uint32_t>& indices) { return test::sphereVertices(48, 96, indices); }

glm::mat4 placed(const glm::vec3& centre, float radius) {
    return glm::scale(glm::translate(glm::mat4(1.0f), centre), glm::vec3(radius));
}

// The balls as emissive spheres under no light, and an owner sphere of
// radius 0.5 at the origin.
ProbeScene makeProbeScene(const std::vector<Ball>& balls, const engine::Material& ownerMaterial) {
    ProbeScene s;
    s.balls = balls;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = sphere(indices);
    for (const Ball& ball : balls) {
        s.builder.addMesh(vertices, indices, s.builder.addMaterial(test::emissiveMaterial(ball.colour)),
                          placed(ball.centre, ball.radius));
        s.ballInstances.push_back(int(s.builder.scene().meshInstances.size()) - 1);
    }
    s.builder.addMesh(vertices, indices, s.builder.addMaterial(ownerMaterial), placed(glm::vec3(0.0f), 0.5f));
    s.owner = int(s.builder.scene().meshInstances.size()) - 1;
    s.builder.addNoLight();
    return s;
}

engine::Material mirrorMaterial() {
    engine::Material m;
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.0f;
    return m;
}

// Black sky, no tone mapping: pixels hold radiance as it is.
test::RenderRequest probeRequest(uint32_t probeSize, uint32_t size = 64) {
    test::RenderRequest r;
    r.width = r.height = size;
    r.settings.tonemap = engine::Tonemap::None;
    r.settings.sky = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), 1.0f};
    r.probes = engine::ProbeOptions{};
    r.probes->size = probeSize;
    return r;
}

glm::vec3 texel(const engine::CubeFaces& cube, int face, uint32_t x, uint32_t y) {
    return glm::vec3(cube.levels0[face][size_t(y) * cube.size + x]);
}

glm::vec3 texelDirection(int face, float x, float y, uint32_t size) {
    return engine::cubeDirection(face, (x + 0.5f) / size, (y + 0.5f) / size);
}

// Each face texel shows what the scene shows in that texel's direction,
// wherever the answer does not change within a texel's reach.
void expectCaptureMatchesScene(const engine::CubeFaces& cube, const std::vector<Ball>& balls, const glm::vec3& centre) {
    const uint32_t n = cube.size;
    for (int face = 0; face < 6; ++face) {
        int checked = 0, markers = 0, mismatches = 0;
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const glm::vec3 expected = trace(balls, centre, texelDirection(face, float(x), float(y), n));
                bool robust = true;
                for (glm::vec2 o : {glm::vec2(-1, 0), glm::vec2(1, 0), glm::vec2(0, -1), glm::vec2(0, 1)})
                    robust = robust && trace(balls, centre, texelDirection(face, x + o.x, y + o.y, n)) == expected;
                if (!robust) continue;
                ++checked;
                if (expected == glm::vec3(0.9f)) ++markers;
                const glm::vec3 actual = texel(cube, face, x, y);
                if (glm::length(actual - expected) > 0.03f && mismatches++ < 5)
                    ADD_FAILURE() << "face " << face << " texel " << x << "," << y << ": expected " << expected.r << ","
                                  << expected.g << "," << expected.b << ", got " << actual.r << "," << actual.g << ","
                                  << actual.b;
            }
        EXPECT_GT(checked, int(n * n) / 2) << "face " << face;
        EXPECT_GT(markers, 4) << "face " << face << " should show its marker";
        EXPECT_EQ(mismatches, 0) << "face " << face;
    }
}

TEST(Probes, EachFaceShowsTheSceneInItsDirections) {
    engine::Material owner = test::emissiveMaterial({1.0f, 0.0f, 1.0f});
    owner.reflective = true;
    ProbeScene s = makeProbeScene(axisBalls(), owner);
    test::FrameRenderer renderer(s.builder.build(), probeRequest(64));
    ASSERT_EQ(renderer.scene().probeCount(), 1u);
    renderer.frame(engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    const engine::CubeFaces cube = renderer.scene().readProbe(0);
    engine::writeImage(test::outputDir("probe_faces") / "cross.png", engine::cubeCross(cube));
    expectCaptureMatchesScene(cube, s.balls, glm::vec3(0.0f));
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, CapturesCullBackFacesLikeTheMainPass) {
    // A face projection mirrors the image, so the front face must flip with
    // it: a one-sided quad facing the probe shows, one facing away does not.
    test::SceneBuilder b;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = sphere(indices);
    engine::Material owner = mirrorMaterial();
    owner.reflective = true;
    b.addMesh(vertices, indices, b.addMaterial(owner), placed(glm::vec3(0.0f), 0.5f));
    const glm::vec3 colour(0.2f, 0.7f, 0.3f);
    const int glow = b.addMaterial(test::emissiveMaterial(colour));
    b.addQuad({2, 0, 0}, 1.5f, {-1, 0, 0}, {0, 0, 1}, glow);   // faces the probe
    b.addQuad({-2, 0, 0}, 1.5f, {-1, 0, 0}, {0, 0, 1}, glow);  // turns its back on it
    b.addNoLight();
    test::FrameRenderer renderer(b.build(), probeRequest(32));
    renderer.frame(engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    const engine::CubeFaces cube = renderer.scene().readProbe(0);
    EXPECT_LT(glm::length(texel(cube, 0, 16, 16) - colour), 0.03f) << "+X should show the quad's front";
    EXPECT_LT(glm::length(texel(cube, 1, 16, 16)), 0.03f) << "-X should not show the quad's back";
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, LightBeyondHalfFloatRangeKeepsItsHue) {
    // Captures are RGBA16F: a ball glowing at 10^6 must come out finite and
    // as orange as it is, not clipped per channel to white or infinite.
    std::vector<Ball> balls = {{{3, 0, 0}, 1.2f, glm::vec3(1e6f, 5e5f, 1e5f)}};
    ProbeScene s = makeProbeScene(balls, mirrorMaterial());
    test::FrameRenderer renderer(s.builder.build(), probeRequest(16));
    renderer.frame(engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    const glm::vec3 t = texel(renderer.scene().readProbe(0), 0, 8, 8);
    ASSERT_TRUE(std::isfinite(t.r) && std::isfinite(t.g) && std::isfinite(t.b)) << t.r << "," << t.g << "," << t.b;
    EXPECT_GT(t.r, 60000.0f);
    EXPECT_NEAR(t.g / t.r, 0.5f, 0.01f);
    EXPECT_NEAR(t.b / t.r, 0.1f, 0.01f);
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, OwnerNeverAppearsInItsOwnCapture) {
    // The owner glows orange on both sides: seen from inside it would cover
    // every texel. A second probe, on the +X ball, must see it, so that its
    // absence from the first is no accident of the scene.
    const glm::vec3 orange(1.0f, 0.5f, 0.0f);
    engine::Material owner = test::emissiveMaterial(orange);
    owner.doubleSided = true;
    owner.reflective = true;
    ProbeScene s = makeProbeScene(axisBalls(), owner);
    const engine::Scene scene = s.builder.build();
    test::RenderRequest request = probeRequest(32);
    request.probes->add = {scene.nodes[scene.meshInstances[s.ballInstances[0]].node].name};
    test::FrameRenderer renderer(scene, request);
    ASSERT_EQ(renderer.scene().probeCount(), 2u);
    renderer.frame(engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    auto ownerTexels = [&](const engine::CubeFaces& cube) {
        int count = 0;
        for (const auto& face : cube.levels0)
            for (const glm::vec4& t : face) count += glm::length(glm::vec3(t) - orange) < 0.1f;
        return count;
    };
    // Probes follow instance order: the ball's comes first.
    const engine::CubeFaces fromBall = renderer.scene().readProbe(0);
    const engine::CubeFaces fromOwner = renderer.scene().readProbe(1);
    EXPECT_GT(ownerTexels(fromBall), 20) << "the ball's probe should see the owner";
    EXPECT_EQ(ownerTexels(fromOwner), 0) << "the owner appears in its own capture";
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, MirrorSphereShowsWhatItsReflectedRaysHit) {
    // Looking at a mirror sphere at the origin from a diagonal: at each
    // pixel, reflect the eye ray about the sphere's normal and cast it. A
    // probe's cube map answers as if from the centre, so pixels are checked
    // where rays from the surface point and from the centre agree.
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    const uint32_t size = 96;
    test::FrameRenderer renderer(s.builder.build(), probeRequest(128, size));
    const glm::vec3 eye = glm::normalize(glm::vec3(1.0f, 0.7f, 1.3f)) * 2.2f;
    const engine::View view = engine::viewLookAt(eye, {0, 0, 0}, {0, 1, 0}, glm::radians(32.0f), 1.0f, 0.05f);
    const engine::Pixels p = renderer.frame(view);
    engine::writeImage(test::outputDir("probe_mirror_sphere") / "mirror.png", p);
    int checked = 0, coloured = 0;
    for (uint32_t py = 0; py < size; py += 2)
        for (uint32_t px = 0; px < size; px += 2) {
            const glm::vec3 d = test::pixelRay(view, px, py, size);
            const float b = glm::dot(eye, d), c = glm::dot(eye, eye) - 0.25f;
            if (b * b - c < 0.0f) continue;
            const glm::vec3 hit = eye + d * (-b - std::sqrt(b * b - c));
            const glm::vec3 n = glm::normalize(hit);
            if (glm::dot(n, -d) < 0.4f) continue;  // near the rim the reflection changes too fast per pixel
            const glm::vec3 r = glm::reflect(d, n);
            const glm::vec3 expected = trace(s.balls, glm::vec3(0.0f), r);
            bool robust = trace(s.balls, hit, r) == expected;
            for (glm::vec3 jitter : {glm::vec3(0.03f, 0, 0), glm::vec3(0, 0.03f, 0), glm::vec3(0, 0, 0.03f)})
                robust = robust && trace(s.balls, glm::vec3(0.0f), r + jitter) == expected &&
                         trace(s.balls, glm::vec3(0.0f), r - jitter) == expected;
            if (!robust) continue;
            ++checked;
            coloured += expected != glm::vec3(0.0f);
            // A mirror (f0 = 1) reflects all but the split-sum table's few percent.
            const glm::vec3 actual = test::pixelLinear(p, px, py);
            EXPECT_LT(glm::length(actual - expected), 0.08f)
                << "pixel " << px << "," << py << ": expected " << expected.r << "," << expected.g << "," << expected.b
                << ", got " << actual.r << "," << actual.g << "," << actual.b;
        }
    EXPECT_GT(checked, 300);
    EXPECT_GT(coloured, 40) << "the mirror should show some balls";
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, CaptureFollowsAMovingObjectInTheNextFrame) {
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::FrameRenderer renderer(s.builder.build(), probeRequest(32));
    const engine::View view = engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f);
    renderer.frame(view);
    const glm::vec3 before = texel(renderer.scene().readProbe(0), 0, 16, 16);
    EXPECT_LT(glm::length(before - s.balls[0].colour), 0.03f) << "the +X face should show the +X ball";

    // The +X ball moves in front of the -Z ball: gone from +X, and -Z's
    // centre shows it instead.
    engine::MeshInstance& ball = renderer.scene().scene().meshInstances[s.ballInstances[0]];
    ball.world = placed({0.0f, 0.0f, -1.8f}, 0.8f);
    s.balls[0].centre = {0.0f, 0.0f, -1.8f};
    renderer.frame(view);
    const engine::CubeFaces after = renderer.scene().readProbe(0);
    EXPECT_LT(glm::length(texel(after, 0, 16, 16)), 0.03f) << "+X should now see the black sky";
    EXPECT_LT(glm::length(texel(after, 5, 16, 16) - s.balls[0].colour), 0.03f)
        << "-Z should now see the moved ball in front of its own";
    expectCaptureMatchesScene(after, s.balls, glm::vec3(0.0f));
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, CapturesHoldThePanoramaAsBackground) {
    // Nothing but the owner: every texel of the capture is the panorama's
    // colour for its direction.
    test::SceneBuilder b;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = sphere(indices);
    b.addMesh(vertices, indices, b.addMaterial(mirrorMaterial()), placed(glm::vec3(0.0f), 0.5f));
    b.addNoLight();
    test::RenderRequest request = probeRequest(32);
    request.panorama = test::directionPanorama(512);
    test::FrameRenderer renderer(b.build(), request);
    renderer.frame(engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    const engine::CubeFaces cube = renderer.scene().readProbe(0);
    for (int face = 0; face < 6; ++face)
        for (uint32_t y = 1; y < 32; y += 5)
            for (uint32_t x = 1; x < 32; x += 5) {
                const glm::vec3 expected = test::directionColour(texelDirection(face, float(x), float(y), 32));
                EXPECT_LT(glm::length(texel(cube, face, x, y) - expected), 0.04f)
                    << "face " << face << " texel " << x << "," << y;
            }
    EXPECT_VALIDATION_SILENT();
}

TEST(Probes, NormalMapDisturbsTheReflectionOnlyWhereItIsNotFlat) {
    // A mirror quad facing the camera reflects a panorama through its probe.
    // Its normal map is flat on the left half and rippled on the right: the
    // bumped and the unmapped mirror agree on the left and differ on the right.
    auto mirrorQuad = [](bool bumped) {
        test::SceneBuilder b;
        engine::Material m = mirrorMaterial();
        m.reflective = true;
        if (bumped) {
            const uint32_t n = 64;
            engine::Image map{"ripples", n, n, {}};
            for (uint32_t y = 0; y < n; ++y)
                for (uint32_t x = 0; x < n; ++x) {
                    const float slope = x < n / 2 ? 0.0f : 0.5f * std::sin(float(x) * 0.6f);
                    const glm::vec3 normal = glm::normalize(glm::vec3(slope, 0.0f, 1.0f)) * 0.5f + 0.5f;
                    for (int c = 0; c < 3; ++c) map.rgba8.push_back(uint8_t(std::lround(normal[c] * 255.0f)));
                    map.rgba8.push_back(255);
                }
            m.normalTexture.texture = b.addTexture(map);
        }
        b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
        b.addNoLight();
        return b.build();
    };
    test::RenderRequest request = probeRequest(64, 64);
    request.panorama = test::directionPanorama(512);
    const engine::View view = engine::viewLookAt({0, 0, 2.0f}, {0, 0, 0}, {0, 1, 0}, glm::radians(40.0f), 1.0f, 0.05f);
    const engine::Pixels flat = test::FrameRenderer(mirrorQuad(false), request).frame(view);
    const engine::Pixels bumped = test::FrameRenderer(mirrorQuad(true), request).frame(view);
    const std::filesystem::path out = test::outputDir("probe_bumped_mirror");
    engine::writeImage(out / "flat.png", flat);
    engine::writeImage(out / "bumped.png", bumped);
    // The quad fills the view; its left half is x < 32.
    double leftDifference = 0.0, rightDifference = 0.0;
    int left = 0, right = 0;
    for (uint32_t y = 14; y < 50; ++y)
        for (uint32_t x = 14; x < 50; ++x) {
            if (x >= 29 && x <= 34) continue;  // the seam, where filtering mixes both halves
            const float d = glm::length(test::pixelBytes(flat, x, y) - test::pixelBytes(bumped, x, y));
            (x < 32 ? leftDifference : rightDifference) += d;
            ++(x < 32 ? left : right);
        }
    // A flat texel stores 0.5 as 128/255, which tilts the normal by 0.2
    // degrees: about a byte of difference, and no more.
    EXPECT_LT(leftDifference / left, 2.5) << "the flat half should reflect as the unmapped mirror";
    EXPECT_GT(rightDifference / right, 15.0) << "the rippled half should bend the reflection";
    EXPECT_VALIDATION_SILENT();
}

struct ProbeMap {
    engine::EnvironmentMap map;
    engine::ParaboloidCapture capture = engine::ParaboloidCapture::Resample;
};
class ProbeMaps : public testing::TestWithParam<ProbeMap> {};

TEST_P(ProbeMaps, FramesInFlightKeepSynchronisationValidationSilent) {
    // As the viewer renders: two frames in flight, each waiting only for the
    // frame that last used its slot, with the scene moving in between; with
    // sphere maps, remade every frame, and paraboloids, remade on capture or
    // drawn directly.
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::RenderRequest request = probeRequest(32);
    request.settings.environmentMap = request.probes->environmentMap = GetParam().map;
    request.probes->paraboloidCapture = GetParam().capture;
    test::FrameRenderer frames(s.builder.build(), request);
    engine::Context& context = frames.context();
    VkDevice device = context.device();
    engine::RenderTarget target(context, 64, 64, VK_SAMPLE_COUNT_1_BIT);
    engine::FramesInFlight inFlight(context);

    const engine::View view = engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f);
    for (uint32_t frame = 0; frame < 6; ++frame) {
        const uint32_t slot = inFlight.slot();
        ASSERT_EQ(slot, frame % engine::Renderer::kFramesInFlight);
        VkCommandBuffer cmd = inFlight.begin();
        if (frame >= engine::Renderer::kFramesInFlight) {
            const std::optional<engine::FrameTimings> timings = frames.renderer().timings(slot);
            if (timings) {
                EXPECT_EQ(timings->probeFaces, 6u);  // every face of the one probe, by default
            }
        }
        frames.scene().scene().meshInstances[s.ballInstances[0]].world =
            placed({3.0f, 0.2f * float(frame), 0.0f}, 0.8f);
        frames.renderer().record(cmd, slot, target, frames.scene(), view, frames.request().settings);
        inFlight.submit();
    }
    ASSERT_EQ(vkDeviceWaitIdle(device), VK_SUCCESS);
    EXPECT_VALIDATION_SILENT();
}

INSTANTIATE_TEST_SUITE_P(Kinds, ProbeMaps,
                         testing::Values(ProbeMap{engine::EnvironmentMap::Cube},
                                         ProbeMap{engine::EnvironmentMap::Sphere},
                                         ProbeMap{engine::EnvironmentMap::Paraboloid},
                                         ProbeMap{engine::EnvironmentMap::Paraboloid,
                                                  engine::ParaboloidCapture::Warp}));

TEST(Probes, GgxLevelsAreTheCpuFilterOfTheCaptureUpToTheRoughestThatReadsThem) {
    // A rough metal (0.6) reads up to level 0.6 * 8 + log2(64) - 8 = 2.8 of a
    // 64 probe: levels 1 to 3 are prefiltered on the GPU, each as
    // engine::filteredLevels filters the capture's level 0 on the CPU.
    engine::Material rough = mirrorMaterial();
    rough.roughnessFactor = 0.6f;
    rough.reflective = true;
    ProbeScene s = makeProbeScene(axisBalls(), rough);
    test::RenderRequest request = probeRequest(64);
    ASSERT_EQ(request.probes->mipFilter, engine::MipFilter::Ggx) << "the default";
    test::FrameRenderer renderer(s.builder.build(), request);
    renderer.frame(engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    const engine::EnvironmentProbe& probe = renderer.scene().probe(0);
    ASSERT_TRUE(probe.prefiltered());
    EXPECT_EQ(probe.filteredLevels(), 3u);
    const engine::CubeFaces capture = engine::readCubeFaces(renderer.context(), probe.cube());
    const engine::CubeLevels ggx = engine::filteredLevels(capture, engine::MipFilter::Ggx);
    const engine::CubeLevels box = engine::filteredLevels(capture, engine::MipFilter::Box);
    // The sum of the texels' differences from `expected`'s, over the sum of their lengths.
    auto relativeDifference = [](const engine::CubeFaces& gpu, const engine::CubeLevels& expected, uint32_t level) {
        double difference = 0.0, total = 0.0;
        for (int face = 0; face < 6; ++face)
            for (size_t i = 0; i < gpu.levels0[face].size(); ++i) {
                const glm::vec3 a(gpu.levels0[face][i]), b(expected.levels[level][face][i]);
                difference += glm::length(a - b);
                total += glm::length(b);
            }
        return difference / total;
    };
    for (uint32_t level = 0; level <= 3; ++level) {
        const engine::CubeFaces gpu = engine::readCubeFaces(renderer.context(), probe.sampled(), level);
        // The GPU's cube filtering is seamless, the CPU's clamps at face
        // edges: they agree to about 1%, where box levels are further off.
        const double fromGgx = relativeDifference(gpu, ggx, level);
        EXPECT_LT(fromGgx, 0.02) << "level " << level;
        if (level > 0) {
            EXPECT_GT(relativeDifference(gpu, box, level), 3.0 * fromGgx) << "level " << level;
        }
    }
    // A 256 mirror (the shading's 0.03 floor) reads levels 0 and 1; a 64 one level 0 alone, as with box levels.
    EXPECT_EQ(engine::EnvironmentProbe(renderer.context(), 256, engine::MipFilter::Ggx, 0.03f).filteredLevels(), 1u);
    EXPECT_FALSE(engine::EnvironmentProbe(renderer.context(), 64, engine::MipFilter::Ggx, 0.03f).prefiltered());
    EXPECT_FALSE(engine::EnvironmentProbe(renderer.context(), 64, engine::MipFilter::Box, 1.0f).prefiltered());
    EXPECT_VALIDATION_SILENT();
}

// Probes that capture only what changed (ProbeUpdate::OnChange). The balls
// on the axes each lie in one face's frustum alone.
test::RenderRequest onChangeRequest(uint32_t faceBudget = 0) {
    test::RenderRequest r = probeRequest(32);
    r.settings.probeUpdate = engine::ProbeUpdate::OnChange;
    r.settings.probeFacesPerFrame = faceBudget;
    return r;
}

const engine::View kProbeView = engine::viewLookAt({0, 0, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f);

std::vector<uint64_t> capturesPerFace(const engine::LiveScene& scene) {
    std::vector<uint64_t> captures;
    for (uint32_t face = 0; face < 6; ++face) captures.push_back(scene.probeSchedule().captures({0, face}));
    return captures;
}

TEST(ProbeUpdates, AStaticSceneCapturesItsProbeOnceAndItsReflectionStays) {
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::FrameRenderer frames(s.builder.build(), onChangeRequest());
    const engine::Pixels first = frames.frame(kProbeView);
    EXPECT_EQ(frames.scene().probeSchedule().capturedFaces(), 6u);
    engine::Pixels later;
    for (int frame = 0; frame < 3; ++frame) later = frames.frame(kProbeView);
    // The camera moving changes nothing a probe sees (the scene has its own
    // lights, none of which follows the camera).
    frames.frame(engine::viewLookAt({0.3f, 0.2f, 1.5f}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f));
    EXPECT_EQ(frames.scene().probeSchedule().capturedFaces(), 6u);
    const std::optional<engine::FrameTimings> timings = frames.renderer().timings(0);
    ASSERT_TRUE(timings);
    EXPECT_EQ(timings->probeFaces, 0u);
    EXPECT_EQ(later.rgba, first.rgba);
    EXPECT_VALIDATION_SILENT();
}

TEST(ProbeUpdates, AParaboloidDrawnDirectlyIsDrawnWholeOnceAndAgainWhenAnyFaceChanges) {
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::RenderRequest request = onChangeRequest(1);
    request.settings.environmentMap = request.probes->environmentMap = engine::EnvironmentMap::Paraboloid;
    request.probes->paraboloidCapture = engine::ParaboloidCapture::Warp;
    test::FrameRenderer frames(s.builder.build(), request);
    const engine::Pixels first = frames.frame(kProbeView);
    for (int frame = 0; frame < 3; ++frame) EXPECT_EQ(frames.frame(kProbeView).rgba, first.rgba);
    EXPECT_EQ(capturesPerFace(frames.scene()), std::vector<uint64_t>(6, 1));
    // The +X ball moves: under a budget of one face, the whole map, once.
    frames.scene().scene().meshInstances[s.ballInstances[0]].world = placed({3.0f, 0.3f, 0.0f}, 0.8f);
    frames.frame(kProbeView);
    frames.frame(kProbeView);
    EXPECT_EQ(capturesPerFace(frames.scene()), std::vector<uint64_t>(6, 2));
    EXPECT_VALIDATION_SILENT();
}

TEST(ProbeUpdates, AMovedObjectRecapturesExactlyTheFacesThatSawOrSeeIt) {
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::FrameRenderer frames(s.builder.build(), onChangeRequest());
    frames.frame(kProbeView);
    // The +X ball moves within the +X face's frustum: that face alone.
    engine::Scene& scene = frames.scene().scene();
    scene.meshInstances[s.ballInstances[0]].world = placed({3.0f, 0.2f, 0.0f}, 0.8f);
    frames.frame(kProbeView);
    EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{2, 1, 1, 1, 1, 1}));
    // Then to between +X and +Y: the face it leaves, +X, and the one it now
    // also shows in, +Y.
    scene.meshInstances[s.ballInstances[0]].world = placed(glm::vec3(2.1f, 2.1f, 0.0f), 0.8f);
    const engine::Pixels moved = frames.frame(kProbeView);
    EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{3, 1, 2, 1, 1, 1}));

    // What it shows is what capturing every face shows.
    test::FrameRenderer always(scene, probeRequest(32));
    EXPECT_EQ(moved.rgba, always.frame(kProbeView).rgba);
    EXPECT_VALIDATION_SILENT();
}

// The +X ball moves to 6 degrees from the +Z face's frustum, under a probe
// of `size` whose owner is `owner`: +X alone is captured again, and every
// one of the probe's `levels` GGX levels is what capturing and filtering
// the whole probe gives, to the bit.
void expectPartialFilterExact(const engine::Material& owner, uint32_t size, uint32_t levels) {
    ProbeScene s = makeProbeScene(axisBalls(), owner);
    test::RenderRequest request = onChangeRequest();
    request.probes->size = size;
    test::FrameRenderer frames(s.builder.build(), request);
    frames.frame(kProbeView);
    engine::Scene& scene = frames.scene().scene();
    scene.meshInstances[s.ballInstances[0]].world = placed(glm::vec3(3.6f, 0.0f, 1.9f), 0.8f);
    frames.frame(kProbeView);
    EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{2, 1, 1, 1, 1, 1}));
    const engine::EnvironmentProbe& probe = frames.scene().probe(0);
    ASSERT_EQ(probe.filteredLevels(), levels);

    test::RenderRequest alwaysRequest = probeRequest(32);
    alwaysRequest.probes->size = size;
    test::FrameRenderer always(scene, alwaysRequest);
    always.frame(kProbeView);
    for (uint32_t level = 0; level <= levels; ++level) {
        const engine::CubeFaces partly = engine::readCubeFaces(frames.context(), probe.sampled(), level);
        const engine::CubeFaces whole =
            engine::readCubeFaces(always.context(), always.scene().probe(0).sampled(), level);
        for (int face = 0; face < 6; ++face) {
            size_t differing = 0;
            for (size_t i = 0; i < whole.levels0[face].size(); ++i)
                differing += partly.levels0[face][i] != whole.levels0[face][i];
            EXPECT_EQ(differing, 0u) << "level " << level << " face " << face;
        }
    }
}

TEST(ProbeUpdates, GgxLevelsFilterAgainOnlyWhatTheFacesCapturedAgainReach) {
    // A 256 mirror's probe prefilters level 1, whose texels read up to
    // engine::prefilterReach texels across their face's edges: +X is
    // filtered again, and strips of the faces around it, +Z's among them,
    // which reads the ball's new place in +X's coarse levels.
    ASSERT_LT(engine::prefilterReach(1, 256), 128u) << "strips, not whole faces";
    expectPartialFilterExact(mirrorMaterial(), 256, 1);
    EXPECT_VALIDATION_SILENT();
}

TEST(ProbeUpdates, GgxLevelsReachingAcrossAFaceFilterEveryFaceAgain) {
    // A 64 probe of a rough metal (0.6) filters levels 1 to 3, whose samples
    // reach past the faces around +X into the opposite one, -X.
    engine::Material rough = mirrorMaterial();
    rough.roughnessFactor = 0.6f;
    rough.reflective = true;
    ASSERT_EQ(engine::prefilterReach(1, 64), 32u) << "the whole face";
    expectPartialFilterExact(rough, 64, 3);
    EXPECT_VALIDATION_SILENT();
}

TEST(ProbeUpdates, ACoarseCaptureIsASmallerOneUntilFullSizeIsAskedAgain) {
    // A 256 mirror's probe, prefiltered. The +X ball moves while probes
    // capture at level L: +X alone is captured again, into level L, as a
    // probe of 256 >> L captures it, and the mirror reads the box chain from
    // level L. Full size again, +X alone is captured again, and everything is
    // as capturing and filtering every face at full size makes it.
    for (uint32_t level : {1u, 2u}) {
        SCOPED_TRACE("level " + std::to_string(level));
        ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
        test::RenderRequest request = onChangeRequest();
        request.probes->size = 256;
        test::FrameRenderer frames(s.builder.build(), request);
        const engine::Pixels before = frames.frame(kProbeView);
        engine::Scene& scene = frames.scene().scene();
        scene.meshInstances[s.ballInstances[0]].world = placed(glm::vec3(3.6f, 0.0f, 1.9f), 0.8f);
        frames.request().settings.probeCaptureLevel = level;
        const engine::Pixels coarse = frames.frame(kProbeView);
        EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{2, 1, 1, 1, 1, 1}));
        EXPECT_EQ(frames.scene().probeSchedule().coarsestLevel(0), level);
        const engine::EnvironmentProbe& probe = frames.scene().probe(0);
        ASSERT_TRUE(probe.prefiltered());
        ASSERT_EQ(probe.coarsestCaptureLevel(), 3u) << "down to 32 texels";

        test::RenderRequest smallRequest = probeRequest(32);
        smallRequest.probes->size = 256 >> level;
        test::FrameRenderer small(scene, smallRequest);
        small.frame(kProbeView);
        const engine::CubeFaces captured = engine::readCubeFaces(frames.context(), probe.cube(), level);
        const engine::CubeFaces smaller = engine::readCubeFaces(small.context(), small.scene().probe(0).cube());
        EXPECT_EQ(captured.levels0[0], smaller.levels0[0]) << "+X, captured coarse";
        EXPECT_NE(captured.levels0[4], smaller.levels0[4]) << "+Z, not captured: its box chain of 256";

        frames.request().settings.probeCaptureLevel = 0;
        const engine::Pixels full = frames.frame(kProbeView);
        EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{3, 1, 1, 1, 1, 1}));
        EXPECT_EQ(frames.scene().probeSchedule().coarsestLevel(0), 0u);
        test::RenderRequest alwaysRequest = probeRequest(32);
        alwaysRequest.probes->size = 256;
        test::FrameRenderer always(scene, alwaysRequest);
        EXPECT_EQ(full.rgba, always.frame(kProbeView).rgba);
        EXPECT_NE(coarse.rgba, full.rgba);
        EXPECT_NE(coarse.rgba, before.rgba);
    }
    EXPECT_VALIDATION_SILENT();
}

// Gives every primitive one level of detail, made by hand and unmistakable:
// its triangles above its centre, said to stray nothing (drawn under any
// limit above 0).
void giveUpperHalfLevels(engine::Scene& scene) {
    for (engine::Mesh& mesh : scene.meshes)
        for (engine::Primitive& primitive : mesh.primitives) {
            engine::LevelOfDetail upper{uint32_t(scene.indices.size()), 0, 0.0f};
            for (uint32_t i = primitive.firstIndex; i < primitive.firstIndex + primitive.indexCount; i += 3) {
                float y = 0.0f;
                for (uint32_t k = 0; k < 3; ++k) y += scene.vertices[scene.indices[i + k]].position.y;
                if (y <= 3.0f * primitive.bounds.center().y) continue;
                for (uint32_t k = 0; k < 3; ++k) scene.indices.push_back(scene.indices[i + k]);
                upper.indexCount += 3;
            }
            primitive.levelsOfDetail = {upper};
        }
}

TEST(ProbeUpdates, OnlyCoarseCapturesDrawLevelsOfDetail) {
    // A full-size capture is exact whatever the limit (every coarse one is
    // taken again at full size before a still frame, so the content keys
    // need not say which levels a face drew).
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    engine::Scene scene = s.builder.build();
    giveUpperHalfLevels(scene);
    const auto capture = [&](uint32_t level, float detailPixels) {
        test::RenderRequest request = onChangeRequest();
        request.probes->size = 64;
        request.settings.probeCaptureLevel = level;
        request.settings.levelOfDetailPixels = detailPixels;
        test::FrameRenderer frames(scene, request);
        frames.frame(kProbeView);
        return engine::readCubeFaces(frames.context(), frames.scene().probe(0).cube(), level);
    };
    EXPECT_EQ(capture(0, 1.0f).levels0, capture(0, 0.0f).levels0);
    const engine::CubeFaces coarse = capture(1, 1.0f), exact = capture(1, 0.0f);
    // +X's ball fills the face's middle: its lower half is gone (rows run
    // down the face, along -Y), its upper half stays.
    ASSERT_EQ(coarse.size, 32u);
    const uint32_t middle = coarse.size / 2;
    EXPECT_EQ(texel(coarse, 0, middle, middle - 2), texel(exact, 0, middle, middle - 2));
    EXPECT_NE(texel(exact, 0, middle, middle + 2), glm::vec3(0.0f));
    EXPECT_EQ(texel(coarse, 0, middle, middle + 2), glm::vec3(0.0f));
    EXPECT_VALIDATION_SILENT();
}

TEST(ProbeUpdates, ACoarseCaptureIsNoSmallerThanThirtyTwoTexels) {
    // A 64 probe asked for level 3 captures at level 1, first captures
    // included: each face as a 32 probe captures it.
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::RenderRequest request = onChangeRequest();
    request.probes->size = 64;
    request.settings.probeCaptureLevel = 3;
    test::FrameRenderer frames(s.builder.build(), request);
    frames.frame(kProbeView);
    const engine::EnvironmentProbe& probe = frames.scene().probe(0);
    EXPECT_EQ(probe.coarsestCaptureLevel(), 1u);
    EXPECT_EQ(frames.scene().probeSchedule().coarsestLevel(0), 1u);
    test::FrameRenderer small(frames.scene().scene(), probeRequest(32));
    small.frame(kProbeView);
    const engine::CubeFaces captured = engine::readCubeFaces(frames.context(), probe.cube(), 1);
    EXPECT_EQ(captured.levels0, engine::readCubeFaces(small.context(), small.scene().probe(0).cube()).levels0);
    EXPECT_VALIDATION_SILENT();
}

TEST(ProbeUpdates, ABudgetOfOneFaceCatchesUpFaceByFace) {
    ProbeScene s = makeProbeScene(axisBalls(), mirrorMaterial());
    test::FrameRenderer frames(s.builder.build(), onChangeRequest(1));
    frames.frame(kProbeView);  // first captures take every face, budget or not
    EXPECT_EQ(frames.scene().probeSchedule().capturedFaces(), 6u);
    // The +X and +Z balls move: two faces out of date, one a frame.
    engine::Scene& scene = frames.scene().scene();
    scene.meshInstances[s.ballInstances[0]].world = placed({3.0f, -0.3f, 0.0f}, 0.8f);
    scene.meshInstances[s.ballInstances[8]].world = placed({0.3f, 0.0f, 3.0f}, 0.8f);
    const engine::Pixels halfway = frames.frame(kProbeView);
    EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{2, 1, 1, 1, 1, 1}));
    const engine::Pixels caughtUp = frames.frame(kProbeView);
    EXPECT_EQ(capturesPerFace(frames.scene()), (std::vector<uint64_t>{2, 1, 1, 1, 2, 1}));
    test::FrameRenderer always(scene, probeRequest(32));
    const engine::Pixels exact = always.frame(kProbeView);
    EXPECT_NE(halfway.rgba, exact.rgba);
    EXPECT_EQ(caughtUp.rgba, exact.rgba);
    EXPECT_VALIDATION_SILENT();
}

}  // namespace

