// KHR_draco_mesh_compression and EXT_meshopt_compression: files written here
// with the libraries' own encoders load to the geometry they encode, within
// the precision of each quantisation; what the extensions forbid is refused.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include <meshoptimizer.h>

#include <glm/gtc/quaternion.hpp>

#include "analytic_grid.h"
#include "compressed_documents.h"
#include "loader_test_support.h"
#include "reflect/scene/animate.h"

using namespace loader_test;

namespace {

using test::dracoDocument;
using test::DracoGrid;
using test::gridCorners;
using test::gridIndices;
using test::gridNormalAt;
using test::gridUvAt;
using test::kGridCells;
using test::meshoptDocument;

// Every loaded vertex carries the normal and UV its position calls for, every
// triangle faces +Z, and together they cover the unit square.
void expectGrid(const engine::Scene& scene, float positionTolerance, float normalTolerance, float uvTolerance) {
    ASSERT_EQ(scene.indices.size(), size_t(kGridCells * kGridCells * 6));
    for (const engine::Vertex& v : scene.vertices) {
        EXPECT_GE(v.position.x, -positionTolerance);
        EXPECT_LE(v.position.x, 1 + positionTolerance);
        EXPECT_NEAR(v.position.z, 0.0f, positionTolerance);
        EXPECT_GT(glm::dot(v.normal, gridNormalAt(v.position)), 1.0f - normalTolerance)
            << v.position.x << "," << v.position.y;
        EXPECT_NEAR(v.uv0.x, gridUvAt(v.position).x, uvTolerance);
        EXPECT_NEAR(v.uv0.y, gridUvAt(v.position).y, uvTolerance);
    }
    double area = 0;
    for (size_t t = 0; t < scene.indices.size(); t += 3) {
        const glm::vec3 a = scene.vertices[scene.indices[t]].position;
        const glm::vec3 b = scene.vertices[scene.indices[t + 1]].position;
        const glm::vec3 c = scene.vertices[scene.indices[t + 2]].position;
        const float facing = glm::cross(b - a, c - a).z;
        EXPECT_GT(facing, 0.0f) << "triangle " << t / 3 << " is wound clockwise";
        area += 0.5 * facing;
    }
    EXPECT_NEAR(area, 1.0, 1e-3);
}

}  // namespace

TEST(Draco, QuantisedEdgebreakerGridLoadsWithinItsQuantisation) {
    TempDir dir;
    const DracoGrid grid = test::encodeDracoGrid(true, dir.path());
    const engine::Scene scene = loadText(dir, dracoDocument(grid).json());
    // 14 bits over a unit range, 10-bit octahedral normals, 12-bit UVs.
    expectGrid(scene, 1e-4f, 2e-3f, 1e-3f);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

TEST(Draco, LosslessSequentialGridLoadsExactly) {
    TempDir dir;
    const engine::Scene scene =
        loadText(dir, dracoDocument(test::encodeDracoGrid(false, dir.path()), true, kUnsignedInt).json());
    expectGrid(scene, 0.0f, 1e-6f, 0.0f);
}

TEST(Draco, AGlbLoadsToo) {
    TempDir dir;
    const DracoGrid grid = test::encodeDracoGrid(true, dir.path());
    const GltfBuilder g = dracoDocument(grid);
    const engine::Scene scene = engine::loadScene(dir.write("draco.glb", encodeGlb(g.glbJson(), g.bin.bytes())));
    expectGrid(scene, 1e-4f, 2e-3f, 1e-3f);
}

// A file that only uses the extension has plain accessors too; the
// compressed data is what a loader that reads it must use.
TEST(Draco, TheCompressedDataWinsOverTheFallback) {
    TempDir dir;
    const DracoGrid grid = test::encodeDracoGrid(true, dir.path());
    GltfBuilder g = dracoDocument(grid, false);
    // Fallback accessors whose data is not the grid: all zeros.
    const size_t zeros = g.bin.append(std::vector<float>(grid.points * 3, 0.0f));
    const int view = g.addView(zeros, grid.points * 12);
    for (int a = 0; a < 3; ++a) g.accessors[size_t(a)].insert(1, R"("bufferView":)" + std::to_string(view) + ",");
    const engine::Scene scene = loadText(dir, g.json());
    expectGrid(scene, 1e-4f, 2e-3f, 1e-3f);
}

TEST(Draco, WhatTheExtensionForbidsIsRefused) {
    TempDir dir;
    const DracoGrid grid = test::encodeDracoGrid(true, dir.path());

    GltfBuilder garbage = dracoDocument(grid);
    std::vector<uint8_t> bytes = grid.bytes;
    std::fill(bytes.begin() + 8, bytes.end(), uint8_t{0xA5});
    garbage.bin = BufferBuilder();
    garbage.bin.append(bytes);
    expectTextError(dir, garbage.json(), "cannot decode the Draco data");

    GltfBuilder count = dracoDocument(grid);
    const std::string points = R"("count":)" + std::to_string(grid.points);
    count.accessors[0].replace(count.accessors[0].find(points), points.size(), R"("count":3)");
    expectTextError(dir, count.json(), "has count 3, the decoded data " + std::to_string(grid.points));

    GltfBuilder id = dracoDocument(grid);
    const std::string compressed = R"("POSITION":)" + std::to_string(grid.positionId) + ",";
    id.meshes[0].replace(id.meshes[0].find(compressed, id.meshes[0].find("KHR_draco")), compressed.size(),
                         R"("POSITION":77,)");
    expectTextError(dir, id.json(), "POSITION: the compressed data has no attribute 77");

    GltfBuilder lines = dracoDocument(grid);
    lines.meshes[0].replace(lines.meshes[0].find(R"("indices")"), 0, R"("mode":1,)");
    expectTextError(dir, lines.json(), "mode must be TRIANGLES or TRIANGLE_STRIP");
}

TEST(Meshopt, EveryModeAndFilterDecodes) {
    TempDir dir;
    engine::Scene scene = loadText(dir, meshoptDocument().json());
    // Positions and indices are exact; 8-bit octahedral normals within about
    // a degree; 15-bit mantissas for UVs.
    expectGrid(scene, 0.0f, 2e-4f, 1e-4f);
    EXPECT_FALSE(hasWarning(scene, "no uri")) << "a fallback buffer holds no data by design";

    // Halfway between no turn and a quarter turn about Z: an eighth of one
    // (12-bit quaternion components).
    engine::animateScene(scene, 0.5f);
    const glm::quat eighth = glm::angleAxis(float(M_PI / 4), glm::vec3(0, 0, 1));
    EXPECT_NEAR(std::abs(glm::dot(scene.nodes[0].rotation, eighth)), 1.0f, 1e-5f);
}

TEST(Meshopt, AGlbWithAFallbackBufferLoads) {
    TempDir dir;
    const GltfBuilder g = meshoptDocument();
    const engine::Scene scene = engine::loadScene(dir.write("meshopt.glb", encodeGlb(g.glbJson(), g.bin.bytes())));
    expectGrid(scene, 0.0f, 2e-4f, 1e-4f);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

TEST(Meshopt, WhatTheExtensionForbidsIsRefused) {
    TempDir dir;
    const auto withView0 = [](const std::string& from, const std::string& to) {
        GltfBuilder g = meshoptDocument();
        std::string& view = g.bufferViews[0];
        view.replace(view.find(from), from.size(), to);
        return g.json();
    };
    expectTextError(dir, withView0(R"("mode":"ATTRIBUTES")", R"("mode":"PACKED")"), "has mode 'PACKED'");
    expectTextError(dir, withView0(R"("byteStride":12,"count")", R"("byteStride":6,"count")"),
                    "differs from the bufferView's 12");
    expectTextError(dir, withView0(R"("mode":"ATTRIBUTES")", R"("mode":"ATTRIBUTES","filter":"QUATERNION")"),
                    "QUATERNION needs a byteStride of 8");
    expectTextError(dir,
                    withView0(R"("extensions":{"EXT_meshopt_compression":{"buffer":0)",
                              R"("extensions":{"EXT_meshopt_compression":{"buffer":1)"),
                    "reads its compressed data from fallback buffer 1");

    // A count the compressed bytes cannot hold is refused before anything is
    // allocated for it.
    GltfBuilder huge = meshoptDocument();
    std::string& view = huge.bufferViews[0];
    const std::string count = R"("count":)" + std::to_string(gridCorners().size());
    view.replace(view.find(count), count.size(), R"("count":100000000)");
    const std::string length = R"("byteLength":)" + std::to_string(gridCorners().size() * 12) + ",";
    view.replace(view.find(length), length.size(), R"("byteLength":1200000000,)");
    huge.moreBuffers = {R"({"byteLength":1300000000,"extensions":{"EXT_meshopt_compression":{"fallback":true}}})"};
    EXPECT_NE(loadError(dir.write("huge.glb", encodeGlb(huge.glbJson(), huge.bin.bytes())))
                  .find("more than the codec can encode in them"),
              std::string::npos);

    // Corrupt attribute data: the decoder says so.
    GltfBuilder corrupt = meshoptDocument();
    std::vector<uint8_t> bytes = corrupt.bin.bytes();
    bytes[0] = 0x00;  // the attribute stream's header byte must be 0xa0
    corrupt.bin = BufferBuilder();
    corrupt.bin.append(bytes);
    expectTextError(dir, corrupt.json(), "cannot decode the ATTRIBUTES data");
}
