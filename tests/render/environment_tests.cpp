// Static environments: a panorama seen as the background in every
// direction, a mirror sphere reflecting it where the reflected ray points,
// and a sky changed while frames are in flight.

#include <cmath>

#include <gtest/gtest.h>

#include "analytic_scenes.h"
#include "reflect/environment/environment_map.h"
#include "reflect/output/readback.h"
#include "reflect/passes/frames_in_flight.h"
#include "reflect/passes/render_target.h"
#include "reflect/scene/camera.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

test::RenderRequest environmentOnly(uint32_t size) {
    test::RenderRequest r;
    r.width = r.height = size;
    r.settings.tonemap = engine::Tonemap::None;
    r.panorama = test::directionPanorama(1024);
    return r;
}

TEST(Environment, PanoramaBackgroundShowsEachDirectionsOwnColour) {
    // Looking along all six axes with a wide lens: every pixel shows the
    // colour of the direction it looks along. A mirrored or turned cube face,
    // or a panorama read the wrong way round, shows up at once.
    const uint32_t size = 32;
    const test::RenderRequest request = environmentOnly(size);
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& axis : axes) {
        const glm::vec3 up = std::abs(axis.y) > 0.5f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
        const engine::View view = engine::viewLookAt({0, 0, 0}, axis, up, glm::radians(70.0f), 1.0f, 0.1f);
        const engine::Pixels p = test::render(engine::Scene{}, view, request);
        for (uint32_t y = 2; y < size; y += 7)
            for (uint32_t x = 2; x < size; x += 7) {
                const glm::vec3 expected = test::directionColour(test::pixelRay(view, x, y, size));
                const glm::vec3 actual = test::pixelLinear(p, x, y);
                ASSERT_LT(glm::length(actual - expected), 0.04f)
                    << "looking along " << axis.x << "," << axis.y << "," << axis.z << " at pixel " << x << "," << y;
            }
    }
    EXPECT_VALIDATION_SILENT();
}

class EnvironmentMaps : public testing::TestWithParam<engine::EnvironmentMap> {};

TEST_P(EnvironmentMaps, MirrorSphereReflectsWhereTheReflectedRayPoints) {
    // Seen straight on (orthographically, along -Z), the point (x, y, z) of a
    // unit mirror sphere has normal n = (x, y, z) and reflects the direction
    // r = 2 (n . v) n - v with v = +Z: its colour is that direction's, as
    // the cube holds it or as a sphere or paraboloid map resampled from it.
    test::SceneBuilder b;
    engine::Material mirror;
    mirror.metallicFactor = 1.0f;
    mirror.roughnessFactor = 0.0f;
    std::vector<uint32_t> indices;
    std::vector<engine::Vertex> vertices = test::sphereVertices(96, 192, indices);
    b.addMesh(vertices, indices, b.addMaterial(mirror));
    b.addNoLight();
    const uint32_t size = 64;
    engine::View view = engine::viewLookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.5f, 1.0f, 0.1f, 10.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(1.0f, 1.0f, 0.1f, 10.0f);
    test::RenderRequest request = environmentOnly(size);
    request.settings.environmentMap = GetParam();
    const engine::Pixels p = test::render(b.build(), view, request);
    engine::writeImage(test::outputDir("environment_mirror_sphere_" + std::to_string(int(GetParam()))) /
                           "mirror_sphere.png",
                       p);
    int checked = 0;
    for (uint32_t py = 4; py < size; py += 6)
        for (uint32_t px = 4; px < size; px += 6) {
            const float x = (px + 0.5f) / size * 2.0f - 1.0f, y = 1.0f - (py + 0.5f) / size * 2.0f;
            if (x * x + y * y > 0.6f) continue;  // near the rim the reflection changes too fast per pixel
            const glm::vec3 n(x, y, std::sqrt(1.0f - x * x - y * y));
            const glm::vec3 r = 2.0f * n.z * n - glm::vec3(0, 0, 1);
            const glm::vec3 expected = test::directionColour(r);
            const glm::vec3 actual = test::pixelLinear(p, px, py);
            // A mirror (f0 = 1) reflects all but the split-sum table's few percent.
            EXPECT_LT(glm::length(actual - expected), 0.06f) << "pixel " << px << "," << py;
            ++checked;
        }
    EXPECT_GT(checked, 40);
    EXPECT_VALIDATION_SILENT();
}

std::string mapName(const testing::TestParamInfo<engine::EnvironmentMap>& info) {
    static const char* const names[] = {"cube", "sphere", "paraboloid"};
    return names[int(info.param)];
}

INSTANTIATE_TEST_SUITE_P(Kinds, EnvironmentMaps,
                         testing::Values(engine::EnvironmentMap::Cube, engine::EnvironmentMap::Sphere,
                                         engine::EnvironmentMap::Paraboloid),
                         mapName);

TEST(Environment, SkyChangesWhileFramesAreInFlightShowAtOnceAndRaceNothing) {
    // As the viewer's sky colours change: each frame a new zenith colour, so
    // each frame a new cube map, while the frame before still reads the old
    // one. Synchronisation validation stays silent, and the last frame shows
    // the last colour straight up.
    test::RenderRequest request;
    request.settings.tonemap = engine::Tonemap::None;
    test::FrameRenderer frames(engine::Scene{}, request);
    engine::Context& context = frames.context();
    const uint32_t size = 16;
    engine::RenderTarget target(context, size, size, VK_SAMPLE_COUNT_1_BIT);
    engine::Readback readback(context, size, size);
    engine::FramesInFlight inFlight(context);
    const engine::View view = engine::viewLookAt({0, 0, 0}, {0, 1, 0}, {0, 0, -1}, glm::radians(20.0f), 1.0f, 0.1f);
    engine::RenderSettings settings = request.settings;
    const int frameCount = 6;
    for (int frame = 0; frame < frameCount; ++frame) {
        settings.sky.zenith = glm::vec3(0.1f + 0.1f * float(frame), 0.5f, 0.2f);
        const uint32_t slot = inFlight.slot();
        VkCommandBuffer cmd = inFlight.begin();
        frames.renderer().record(cmd, slot, target, frames.scene(), view, settings);
        if (frame == frameCount - 1) readback.record(cmd, target.color().handle());
        inFlight.submit();
    }
    ASSERT_EQ(vkDeviceWaitIdle(context.device()), VK_SUCCESS);
    const glm::vec3 centre = test::pixelLinear(readback.pixels(), size / 2, size / 2);
    EXPECT_LT(glm::length(centre - settings.sky.zenith), 0.02f)
        << centre.r << "," << centre.g << "," << centre.b;
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
