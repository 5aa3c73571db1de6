// A mirror sphere near the corner of a room of tiled, coloured walls: the
// scene with an analytic answer. Each pixel's expected colour is the tile
// its reflected ray meets, found on the CPU; the cube probe projected onto
// its fitted box, the probe without a box, and the ray-traced reference are
// each measured by the share of the sphere's pixels they get right.

#include <cmath>
#include <iostream>
#include <optional>
#include <ostream>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "analytic_scenes.h"
#include "reflect/environment/environment_map.h"
#include "reflect/raytrace/ray_tracer.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

const glm::vec3 kRoomMin(-2, 0, -2), kRoomMax(2, 4, 2);
const glm::vec3 kSphereCentre(0.9f, 1.0f, -0.9f);
constexpr float kSphereRadius = 0.6f;
constexpr uint32_t kSize = 128;

// Wall w (+X, -X, +Y, -Y, +Z, -Z), tiled in squares of 1 of its colour and
// of half of it.
glm::vec3 wallColour(int wall, bool darkTile) {
    const glm::vec3 colours[6] = {{0.9f, 0.15f, 0.1f}, {0.1f, 0.8f, 0.2f}, {0.85f, 0.85f, 0.85f},
                                  {0.15f, 0.2f, 0.9f}, {0.9f, 0.8f, 0.1f}, {0.8f, 0.1f, 0.8f}};
    return colours[wall] * (darkTile ? 0.5f : 1.0f);
}

bool darkTileAt(const glm::vec3& p, int axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    return (int(std::floor(p[a])) + int(std::floor(p[b]))) % 2 != 0;
}

// What the ray from `origin` (inside the room) along `direction` meets.
glm::vec3 roomColour(const glm::vec3& origin, const glm::vec3& direction) {
    const glm::vec3 exits = glm::max((kRoomMax - origin) / direction, (kRoomMin - origin) / direction);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (exits[a] < exits[axis]) axis = a;
    const glm::vec3 hit = origin + direction * exits[axis];
    return wallColour(2 * axis + (direction[axis] > 0.0f ? 0 : 1), darkTileAt(hit, axis));
}

// How the room's walls are drawn: a quad per tile, or one per wall with the
// tiles in an emissive texture (two triangles that span 90 degrees or more
// as the sphere sees them).
enum class Walls { QuadPerTile, QuadPerWall };

void addTiledWalls(test::SceneBuilder& b) {
    int materials[6][2];
    for (int wall = 0; wall < 6; ++wall)
        for (int dark = 0; dark < 2; ++dark) {
            engine::Material m = test::emissiveMaterial(wallColour(wall, dark != 0));
            m.specularFactor = 0.0f;  // walls show their emission alone
            materials[wall][dark] = b.addMaterial(m);
        }
    for (int wall = 0; wall < 6; ++wall) {
        const int axis = wall / 2;
        const bool positive = wall % 2 == 0;
        glm::vec3 inward(0.0f), tangent(0.0f);
        inward[axis] = positive ? -1.0f : 1.0f;
        tangent[(axis + 1) % 3] = 1.0f;
        const glm::vec3 size = kRoomMax - kRoomMin;
        const int a = (axis + 1) % 3, c = (axis + 2) % 3;
        for (int i = 0; i < int(size[a]); ++i)
            for (int j = 0; j < int(size[c]); ++j) {
                glm::vec3 centre;
                centre[axis] = positive ? kRoomMax[axis] : kRoomMin[axis];
                centre[a] = kRoomMin[a] + float(i) + 0.5f;
                centre[c] = kRoomMin[c] + float(j) + 0.5f;
                b.addQuad(centre, 1.0f, inward, tangent, materials[wall][darkTileAt(centre, axis) ? 1 : 0]);
            }
    }
}

void addTexturedWalls(test::SceneBuilder& b) {
    // 16 texels a tile, so that filtering blurs only their edges; u runs
    // along axis + 1, v along axis + 2, from the room's corner, whose
    // coordinates are even: tile (i, j) is dark where i + j is odd.
    const glm::vec3 size = kRoomMax - kRoomMin;
    constexpr uint32_t kTexels = 64, kTile = 16;
    engine::Image checker{"tiles", kTexels, kTexels, {}};
    constexpr uint8_t kHalf = 188;  // sRGB of linear 0.5
    for (uint32_t y = 0; y < kTexels; ++y)
        for (uint32_t x = 0; x < kTexels; ++x) {
            const uint8_t value = (x / kTile + y / kTile) % 2 != 0 ? kHalf : 255;
            checker.rgba8.insert(checker.rgba8.end(), {value, value, value, 255});
        }
    const int texture = b.addTexture(checker);
    for (int wall = 0; wall < 6; ++wall) {
        engine::Material m = test::emissiveMaterial(wallColour(wall, false));
        m.specularFactor = 0.0f;
        m.emissiveTexture.texture = texture;
        const int axis = wall / 2, a = (axis + 1) % 3, c = (axis + 2) % 3;
        const bool positive = wall % 2 == 0;
        std::vector<engine::Vertex> vertices;
        for (const glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
            engine::Vertex v;
            v.position[axis] = positive ? kRoomMax[axis] : kRoomMin[axis];
            v.position[a] = kRoomMin[a] + corner.x * size[a];
            v.position[c] = kRoomMin[c] + corner.y * size[c];
            v.normal = glm::vec3(0.0f);
            v.normal[axis] = positive ? -1.0f : 1.0f;
            v.tangent = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            v.tangent[a] = 1.0f;
            v.uv0 = v.uv1 = corner;
            vertices.push_back(v);
        }
        // Counter-clockwise seen from inside the room.
        const bool turned = (glm::cross(vertices[1].position - vertices[0].position,
                                        vertices[2].position - vertices[0].position)[axis] > 0.0f) == positive;
        b.addMesh(vertices, turned ? std::vector<uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<uint32_t>{0, 1, 2, 0, 2, 3},
                  b.addMaterial(m));
    }
}

engine::Scene mirrorSphereRoom(Walls walls = Walls::QuadPerTile) {
    test::SceneBuilder b;
    if (walls == Walls::QuadPerTile)
        addTiledWalls(b);
    else
        addTexturedWalls(b);
    engine::Material mirror;
    mirror.metallicFactor = 1.0f;
    mirror.roughnessFactor = 0.0f;
    std::vector<uint32_t> indices;
    const std::vector<engine::Vertex> vertices = test::sphereVertices(64, 128, indices);
    b.addMesh(vertices, indices, b.addMaterial(mirror),
              glm::scale(glm::translate(glm::mat4(1.0f), kSphereCentre), glm::vec3(kSphereRadius)));
    b.addNoLight();
    return b.build();
}

engine::View roomView() {
    return engine::viewLookAt({-1.0f, 2.2f, 1.6f}, kSphereCentre, {0, 1, 0}, glm::radians(26.0f), 1.0f, 0.05f);
}

engine::RenderSettings darkSettings() {
    engine::RenderSettings s;
    s.tonemap = engine::Tonemap::None;
    s.sky = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f};
    return s;
}

// The colour the ray through (x, y) of the view (pixel units, from the top
// left corner) shows: the tile its reflection meets; nullopt off the sphere.
std::optional<glm::vec3> analyticColour(const engine::View& view, float x, float y) {
    const glm::mat4 inverse = glm::inverse(view.projection * view.view);
    const glm::vec2 ndc(x / kSize * 2.0f - 1.0f, y / kSize * 2.0f - 1.0f);
    const glm::vec4 nearPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f), farPoint = inverse * glm::vec4(ndc, 0.5f, 1.0f);
    const glm::vec3 eye = glm::vec3(nearPoint) / nearPoint.w;
    const glm::vec3 d = glm::normalize(glm::vec3(farPoint) / farPoint.w - eye);
    const glm::vec3 oc = eye - kSphereCentre;
    const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - kSphereRadius * kSphereRadius;
    if (b * b - c < 0.0f) return std::nullopt;
    const glm::vec3 hit = eye + d * (-b - std::sqrt(b * b - c));
    return roomColour(hit, glm::reflect(d, glm::normalize(hit - kSphereCentre)));
}

struct Agreement {
    int sphere = 0;  // pixels whose centre sees the sphere
    int single = 0;  // of those, pixels that see a single tile (their corners' rays agree with the centre's)
    int right = 0;   // of those, within tolerance of the tile's colour
    double share() const { return single ? double(right) / single : 0.0; }
};

std::ostream& operator<<(std::ostream& out, const Agreement& a) {
    return out << a.right << " of the " << a.single << " sphere pixels that see one tile right (" << a.sphere
               << " sphere pixels)";
}

// Pixels on a tile's edge show a blend that depends on the filter; those
// inside one tile must show it. A mirror (f0 = 1) reflects all but the
// split-sum table's few percent.
Agreement measure(const engine::Pixels& image, const engine::View& view) {
    Agreement a;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const std::optional<glm::vec3> expected = analyticColour(view, x + 0.5f, y + 0.5f);
            if (!expected) continue;
            ++a.sphere;
            bool single = true;
            for (const glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1)})
                single = single && analyticColour(view, x + corner.x, y + corner.y) == expected;
            if (!single) continue;
            ++a.single;
            const glm::vec3 error = glm::abs(test::pixelLinear(image, x, y) - *expected);
            a.right += std::max({error.r, error.g, error.b}) < 0.1f;
        }
    return a;
}

test::RenderRequest probeRequest(engine::ProbeParallax parallax,
                                 engine::EnvironmentMap map = engine::EnvironmentMap::Cube,
                                 engine::ParaboloidCapture capture = engine::ParaboloidCapture::Resample) {
    test::RenderRequest r;
    r.width = r.height = kSize;
    r.settings = darkSettings();
    r.settings.environmentMap = map;
    r.probes = engine::ProbeOptions{};
    r.probes->parallax = parallax;
    r.probes->environmentMap = map;
    r.probes->paraboloidCapture = capture;
    return r;
}

}  // namespace

TEST(MirrorSphereRoom, TheProbeProjectedOntoItsFittedBoxShowsTheAnalyticReflection) {
    const engine::Pixels image = test::render(mirrorSphereRoom(), roomView(), probeRequest(engine::ProbeParallax::Box));
    engine::writeImage(test::outputDir("mirror_sphere_room_box") / "box.png", image);
    const Agreement a = measure(image, roomView());
    EXPECT_GT(a.single, 4000) << a;
    EXPECT_GE(a.share(), 0.98) << a;
    EXPECT_VALIDATION_SILENT();
}

TEST(MirrorSphereRoom, DrawnWithoutProbeOwnersPipelinesItIsTheSame) {
    // As a still draws it: the walls through pipelines that read the probe's
    // box too, and skip it for draws that reflect no probe.
    const test::RenderRequest own = probeRequest(engine::ProbeParallax::Box);
    test::RenderRequest shared = own;
    shared.settings.probeOwnerPipelines = false;
    const engine::Pixels expected = test::render(mirrorSphereRoom(), roomView(), own);
    const engine::Pixels actual = test::render(mirrorSphereRoom(), roomView(), shared);
    EXPECT_EQ(actual.rgba, expected.rgba);
    const Agreement a = measure(actual, roomView());
    EXPECT_GE(a.share(), 0.98) << a;
    EXPECT_VALIDATION_SILENT();
}

TEST(MirrorSphereRoom, WithoutABoxTheProbeShowsTheRoomFromItsCentre) {
    const engine::Pixels image =
        test::render(mirrorSphereRoom(), roomView(), probeRequest(engine::ProbeParallax::None));
    engine::writeImage(test::outputDir("mirror_sphere_room_no_box") / "no_box.png", image);
    const Agreement a = measure(image, roomView());
    EXPECT_LT(a.share(), 0.9) << a;
    EXPECT_VALIDATION_SILENT();
}

TEST(MirrorSphereRoom, SphereAndParaboloidMapsProjectedOntoTheBoxShowItToo) {
    // Resampled from the probe's cube, each loses a little sharpness: a
    // sphere map at its rim (behind the ball, singular), a paraboloid at its seam.
    for (const engine::EnvironmentMap map : {engine::EnvironmentMap::Sphere, engine::EnvironmentMap::Paraboloid}) {
        const engine::Pixels image =
            test::render(mirrorSphereRoom(), roomView(), probeRequest(engine::ProbeParallax::Box, map));
        engine::writeImage(test::outputDir("mirror_sphere_room_map_" + std::to_string(int(map))) / "map.png", image);
        const Agreement a = measure(image, roomView());
        EXPECT_GE(a.share(), 0.95) << a;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(MirrorSphereRoom, AParaboloidDrawnDirectlyShowsItWhereItsTrianglesAreSmall) {
    // Drawn in a pass per hemisphere with each vertex warped into the map,
    // a triangle's edges stay straight where the map bends them. Tiles of a
    // quad each (at most about 60 degrees across as the sphere sees them)
    // come out right; walls of one quad do not, though a cube captures them
    // as well as the tiles.
    struct Case {
        Walls walls;
        engine::ParaboloidCapture capture;
        const char* name;
    };
    const Case cases[] = {{Walls::QuadPerTile, engine::ParaboloidCapture::Warp, "tiles_warp"},
                          {Walls::QuadPerWall, engine::ParaboloidCapture::Warp, "walls_warp"},
                          {Walls::QuadPerWall, engine::ParaboloidCapture::Resample, "walls_resample"}};
    const std::filesystem::path out = test::outputDir("mirror_sphere_room_warp");
    double shares[3];
    for (size_t i = 0; i < 3; ++i) {
        const engine::Pixels image = test::render(
            mirrorSphereRoom(cases[i].walls), roomView(),
            probeRequest(engine::ProbeParallax::Box, engine::EnvironmentMap::Paraboloid, cases[i].capture));
        engine::writeImage(out / (std::string(cases[i].name) + ".png"), image);
        const Agreement a = measure(image, roomView());
        std::cout << cases[i].name << ": " << a << "\n";
        shares[i] = a.share();
    }
    EXPECT_GE(shares[0], 0.98) << "tiles, warped";
    EXPECT_LT(shares[1], 0.9) << "walls, warped";
    EXPECT_GE(shares[2], 0.95) << "walls, resampled";
    EXPECT_VALIDATION_SILENT();
}

TEST(MirrorSphereRoom, TheRayTracedReferenceShowsTheAnalyticReflection) {
    engine::RayTraceOptions options;
    options.width = options.height = kSize;
    options.samplesPerPixel = 4;
    options.bounces = 1;
    const engine::RenderSettings settings = darkSettings();
    engine::SkyGradient sky = settings.sky;
    sky.intensity = 1.0f;
    const engine::Pixels image =
        engine::rayTrace(mirrorSphereRoom(), roomView(), settings, engine::cubeFromSky(sky, 16), options);
    engine::writeImage(test::outputDir("mirror_sphere_room_traced") / "traced.png", image);
    const Agreement a = measure(image, roomView());
    EXPECT_GE(a.share(), 0.99) << a;
}
