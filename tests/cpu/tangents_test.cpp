// MikkTSpace tangent generation: analytic frames for flat, mirrored, curved
// and hard-edged surfaces, degenerate input, and the welding of the result.
//
// glTF's frame: the tangent points along +u, the bitangent w * cross(N, T)
// points up the normal texture, and glTF's v grows down the image, so the
// bitangent points along -dP/dv.

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

// The header is internal to engine_scene; the tests reach it through the tree.
#include "load/tangents.h"

using engine::Vertex;
using engine::gltf::generateTangents;
using engine::gltf::TriangleMesh;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kTolerance = 1e-4f;
const glm::vec3 kPlusZ{0, 0, 1};

using UvMapping = std::function<glm::vec2(const glm::vec3&)>;

// The usual glTF mapping of the unit square: uv (0,0) at its top-left corner
// (0,1), u along +X, v along -Y.
glm::vec2 standardUv(const glm::vec3& p) { return {p.x, 1.0f - p.y}; }

// u = 2 (x + y), v = 3 (x - y): so x = u/4 + v/6 and y = u/4 - v/6, and
// dP/du = (1/4, 1/4) runs along the diagonal (1,1)/sqrt2. Up the image is
// -dP/dv = (-1/6, 1/6), along (-1,1)/sqrt2 = cross(+Z, (1,1)/sqrt2): w = +1.
glm::vec2 diagonalUv(const glm::vec3& p) { return {2.0f * (p.x + p.y), 3.0f * (p.x - p.y)}; }
const glm::vec3 kDiagonal = glm::normalize(glm::vec3(1, 1, 0));

Vertex vertex(const glm::vec3& position, const glm::vec2& uv, const glm::vec3& normal = kPlusZ) {
    Vertex v;
    v.position = position;
    v.normal = normal;
    v.uv0 = uv;
    return v;
}

std::string text(const glm::vec3& v) {
    std::ostringstream out;
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

testing::AssertionResult near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = kTolerance) {
    if (glm::all(glm::lessThanEqual(glm::abs(actual - expected), glm::vec3(tolerance))))
        return testing::AssertionSuccess();
    return testing::AssertionFailure() << text(actual) << " is not " << text(expected);
}

glm::vec3 tangentOf(const Vertex& v) { return glm::vec3(v.tangent); }
glm::vec3 bitangentOf(const Vertex& v) { return v.tangent.w * glm::cross(v.normal, tangentOf(v)); }

// A unit tangent orthogonal to the normal (when there is one), w = +-1.
void expectOrthonormal(const Vertex& v) {
    const glm::vec3 t = tangentOf(v);
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z)) << text(t);
    EXPECT_NEAR(glm::length(t), 1.0f, kTolerance);
    if (glm::length(v.normal) > 0.0f) {
        EXPECT_NEAR(glm::dot(t, glm::normalize(v.normal)), 0.0f, kTolerance);
    }
    EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f) << v.tangent.w;
}

void expectFrame(const Vertex& v, const glm::vec3& tangent, float w) {
    expectOrthonormal(v);
    EXPECT_TRUE(near(tangentOf(v), tangent));
    EXPECT_EQ(v.tangent.w, w);
}

const Vertex& cornerVertex(const TriangleMesh& mesh, size_t corner) { return mesh.vertices[mesh.indices[corner]]; }

// The unit square in z = 0 facing +Z: corners (0,0), (1,0), (1,1), (0,1),
// two counter-clockwise triangles.
TriangleMesh square(const UvMapping& uv) {
    TriangleMesh mesh;
    for (const glm::vec3& p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)})
        mesh.vertices.push_back(vertex(p, uv(p)));
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

// n x n squares over the unit square sharing their (n+1)^2 vertices.
TriangleMesh grid(int n, const UvMapping& uv) {
    TriangleMesh mesh;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            const glm::vec3 p(float(x) / n, float(y) / n, 0.0f);
            mesh.vertices.push_back(vertex(p, uv(p)));
        }
    const auto at = [n](int x, int y) { return static_cast<uint32_t>(y * (n + 1) + x); };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            mesh.indices.insert(mesh.indices.end(), {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y),
                                                     at(x + 1, y + 1), at(x, y + 1)});
    return mesh;
}

// A unit sphere, rings x segments, u = phi / 2pi around +Y, v = theta / pi
// from the north pole down, texture seen the right way round from outside:
// P = (sin t cos p, cos t, -sin t sin p). The seam column and the pole rows
// repeat their positions with other uvs, as UV spheres do.
TriangleMesh uvSphere(int rings, int segments) {
    TriangleMesh mesh;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j) {
            const glm::vec2 uv(float(j) / segments, float(i) / rings);
            const float theta = kPi * uv.y, phi = 2.0f * kPi * uv.x;
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            mesh.vertices.push_back(vertex(p, uv, p));
        }
    const auto at = [segments](int i, int j) { return static_cast<uint32_t>(i * (segments + 1) + j); };
    // Counter-clockwise seen from outside; at the poles one of each pair has
    // two corners on the pole and no area.
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j)
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                                     at(i + 1, j + 1), at(i, j + 1)});
    return mesh;
}

}  // namespace

TEST(TangentFrames, StandardMappingPointsAlongPlusX) {
    // u grows along +X, so T = dP/du = +X. v grows down the image along -Y,
    // so up the image is +Y, and cross(N, T) = cross(+Z, +X) = +Y already
    // points there: w = +1.
    TriangleMesh mesh = square(standardUv);
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (const Vertex& v : mesh.vertices) {
        expectFrame(v, {1, 0, 0}, 1.0f);
        EXPECT_TRUE(near(bitangentOf(v), {0, 1, 0}));
    }
}

TEST(TangentFrames, MirroredUFlipsTangentAndHandedness) {
    // u = 1 - x grows along -X, so T = -X. v still grows down along -Y, so up
    // is still +Y; cross(+Z, -X) = -Y points down, so w = -1 turns it up.
    TriangleMesh mesh = square([](const glm::vec3& p) { return glm::vec2(1.0f - p.x, 1.0f - p.y); });
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (const Vertex& v : mesh.vertices) {
        expectFrame(v, {-1, 0, 0}, -1.0f);
        EXPECT_TRUE(near(bitangentOf(v), {0, 1, 0}));
    }
}

TEST(TangentFrames, VGrowingUpTheSquareFlipsHandedness) {
    // u = x: T = +X. v = y grows along +Y, so up the image is -Y, while
    // cross(+Z, +X) = +Y: w = -1.
    TriangleMesh mesh = square([](const glm::vec3& p) { return glm::vec2(p.x, p.y); });
    generateTangents(mesh, 0);
    for (const Vertex& v : mesh.vertices) {
        expectFrame(v, {1, 0, 0}, -1.0f);
        EXPECT_TRUE(near(bitangentOf(v), {0, -1, 0}));
    }
}

TEST(TangentFrames, SkewedScaledMappingFollowsU) {
    TriangleMesh mesh = square(diagonalUv);
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (const Vertex& v : mesh.vertices) expectFrame(v, kDiagonal, 1.0f);
}

TEST(TangentFrames, UsesTheChosenUvSet) {
    TriangleMesh mesh = square(standardUv);
    for (Vertex& v : mesh.vertices) v.uv1 = diagonalUv(v.position);
    TriangleMesh second = mesh;
    generateTangents(mesh, 0);
    generateTangents(second, 1);
    for (const Vertex& v : mesh.vertices) expectFrame(v, {1, 0, 0}, 1.0f);
    for (const Vertex& v : second.vertices) expectFrame(v, kDiagonal, 1.0f);
}

TEST(TangentFrames, CornerAnglesWeightTheAverage) {
    // Two triangles share the corner O at the origin. A = (O, (1,0), (0,1))
    // maps uv straight onto XY: dP/du = +X, and its angle at O is 90 degrees.
    // B = (O, (0,1), (-1,1)) has dP/du = +Y and up the image = -X, so
    // (u, up) = (1,0) at (0,1) and (1,1) at (-1,1); its angle at O is 45
    // degrees. glTF's v is -up. O's tangent is (90 X + 45 Y) made unit.
    TriangleMesh mesh;
    mesh.vertices = {vertex({0, 0, 0}, {0, 0}), vertex({1, 0, 0}, {1, 0}), vertex({0, 1, 0}, {0, -1}),
                     vertex({0, 1, 0}, {1, 0}), vertex({-1, 1, 0}, {1, -1})};
    mesh.indices = {0, 1, 2, 0, 3, 4};
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 5u);
    expectFrame(cornerVertex(mesh, 0), glm::normalize(glm::vec3(2, 1, 0)), 1.0f);
    expectFrame(cornerVertex(mesh, 2), {1, 0, 0}, 1.0f);
    expectFrame(cornerVertex(mesh, 5), {0, 1, 0}, 1.0f);
    EXPECT_EQ(mesh.indices[0], mesh.indices[3]);
}

TEST(TangentFrames, FaceTangentsMeetTheNormalPlaneBeforeAveraging) {
    // O at the origin, normal +Z, shared by A = (O, (1,0,0), (0,1,0)), uv
    // straight onto XY (dP/du = +X), and the steep B = (O, (0,1,3), (-1,0,0))
    // with (u, up) = (1,0) and (0,1) there: dP/du = (0,1,3). Both corners
    // span 90 degrees in the XY plane. Each face tangent is projected onto
    // that plane and made unit first, so B counts as much as A: (1,1,0) made
    // unit, not (1, 1/sqrt10, 0).
    TriangleMesh mesh;
    mesh.vertices = {vertex({0, 0, 0}, {0, 0}), vertex({1, 0, 0}, {1, 0}), vertex({0, 1, 0}, {0, -1}),
                     vertex({0, 1, 3}, {1, 0}), vertex({-1, 0, 0}, {0, -1})};
    mesh.indices = {0, 1, 2, 0, 3, 4};
    generateTangents(mesh, 0);
    expectFrame(cornerVertex(mesh, 0), kDiagonal, 1.0f);
    EXPECT_EQ(mesh.indices[0], mesh.indices[3]);
}

TEST(TangentSeams, MirroredRightHalfSplitsTheSeam) {
    // Two squares side by side, x in [0,2]: the left maps u = x, the right
    // mirrors it, u = 2 - x, so the seam x = 1 has u = 1 on both sides and
    // its two vertices are shared. v = 1 - y throughout.
    TriangleMesh mesh;
    for (int y = 0; y <= 1; ++y)
        for (int x = 0; x <= 2; ++x)
            mesh.vertices.push_back(vertex(glm::vec3(x, y, 0), glm::vec2(x <= 1 ? x : 2 - x, 1 - y)));
    mesh.indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    generateTangents(mesh, 0);
    EXPECT_EQ(mesh.vertices.size(), 8u);  // the seam's two vertices, once per side
    for (size_t corner = 0; corner < mesh.indices.size(); ++corner) {
        const Vertex& v = cornerVertex(mesh, corner);
        const bool mirrored = corner >= 6;
        SCOPED_TRACE("corner " + std::to_string(corner));
        // Left as in StandardMappingPointsAlongPlusX, right as in MirroredUFlipsTangentAndHandedness.
        expectFrame(v, mirrored ? glm::vec3(-1, 0, 0) : glm::vec3(1, 0, 0), mirrored ? -1.0f : 1.0f);
        EXPECT_TRUE(near(bitangentOf(v), {0, 1, 0}));
    }
}

TEST(TangentSphere, FramesFollowIncreasingUAndUpTheImage) {
    const int rings = 16, segments = 32;
    TriangleMesh mesh = uvSphere(rings, segments);
    const size_t vertexCount = mesh.vertices.size();
    generateTangents(mesh, 0);
    EXPECT_EQ(mesh.vertices.size(), vertexCount);  // smooth, unmirrored: nothing to split
    for (const Vertex& v : mesh.vertices) {
        SCOPED_TRACE("uv " + std::to_string(v.uv0.x) + ", " + std::to_string(v.uv0.y));
        expectOrthonormal(v);
        EXPECT_EQ(v.tangent.w, 1.0f);
        const float theta = kPi * v.uv0.y, phi = 2.0f * kPi * v.uv0.x;
        if (std::sin(theta) < 0.2f) continue;  // near a pole u has no direction
        const glm::vec3 alongU(-std::sin(phi), 0.0f, -std::cos(phi));  // dP/du, made unit
        const glm::vec3 upImage = -glm::vec3(std::cos(theta) * std::cos(phi), -std::sin(theta),
                                             -std::cos(theta) * std::sin(phi));  // -dP/dv, made unit
        EXPECT_GT(glm::dot(tangentOf(v), alongU), 0.99f);
        EXPECT_GT(glm::dot(bitangentOf(v), upImage), 0.99f);
    }
}

TEST(TangentHardEdges, CubeFacesKeepTheirOwnFrames) {
    // Each face has its own four vertices (own normal), so every cube corner's
    // position is shared by three faces with different normals. Face corners
    // are (N + s T + t B) / 2 with B = cross(N, T), uv ((s+1)/2, (1-t)/2):
    // u along T, up the image along B, so the expected frame is (T, +1).
    const std::array<std::pair<glm::vec3, glm::vec3>, 6> faces = {{{{1, 0, 0}, {0, 0, -1}},
                                                                  {{-1, 0, 0}, {0, 0, 1}},
                                                                  {{0, 1, 0}, {1, 0, 0}},
                                                                  {{0, -1, 0}, {1, 0, 0}},
                                                                  {{0, 0, 1}, {1, 0, 0}},
                                                                  {{0, 0, -1}, {-1, 0, 0}}}};
    TriangleMesh mesh;
    for (const auto& [n, t] : faces) {
        const glm::vec3 b = glm::cross(n, t);
        const uint32_t first = static_cast<uint32_t>(mesh.vertices.size());
        for (const glm::vec2 st : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            mesh.vertices.push_back(
                vertex(0.5f * (n + st.x * t + st.y * b), {(st.x + 1) / 2, (1 - st.y) / 2}, n));
        mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    }
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 24u);
    for (size_t corner = 0; corner < mesh.indices.size(); ++corner) {
        SCOPED_TRACE("corner " + std::to_string(corner));
        const Vertex& v = cornerVertex(mesh, corner);
        EXPECT_EQ(v.normal, faces[corner / 6].first);
        expectFrame(v, faces[corner / 6].second, 1.0f);
    }
}

TEST(TangentDegenerate, ZeroAreaTriangleAloneGetsAnOrthonormalFrame) {
    const glm::vec3 n = glm::normalize(glm::vec3(1, 2, 3));
    TriangleMesh mesh;
    mesh.vertices = {vertex({0, 0, 0}, {0, 0}, n), vertex({1, 0, 0}, {1, 0}, n), vertex({2, 0, 0}, {0, 1}, n)};
    mesh.indices = {0, 1, 2};
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 3u);
    for (const Vertex& v : mesh.vertices) {
        expectOrthonormal(v);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST(TangentDegenerate, ZeroAreaTriangleBorrowsFromItsNeighbours) {
    // A sliver (0, midpoint of edge 0-1, 1) on the diagonally mapped square:
    // its corners at vertices 0 and 1 take the square's frame rather than an
    // arbitrary one (which for +Z would be +X), so nothing is split.
    TriangleMesh mesh = square(diagonalUv);
    const glm::vec3 midpoint(0.5f, 0.0f, 0.0f);
    mesh.vertices.push_back(vertex(midpoint, diagonalUv(midpoint)));
    mesh.indices.insert(mesh.indices.end(), {0, 4, 1});
    generateTangents(mesh, 0);
    EXPECT_EQ(mesh.vertices.size(), 5u);
    for (size_t corner : {0, 1, 2, 3, 4, 5, 6, 8}) expectFrame(cornerVertex(mesh, corner), kDiagonal, 1.0f);
    expectOrthonormal(cornerVertex(mesh, 7));
}

TEST(TangentDegenerate, ZeroUvAreaTriangleBorrowsFromItsNeighbours) {
    // A triangle right of the diagonally mapped square, sharing its vertex 1
    // and giving its other two vertices vertex 1's uv: no uv area. The shared
    // corner takes the square's frame; the other two have nothing to borrow.
    TriangleMesh mesh = square(diagonalUv);
    const glm::vec2 uv = mesh.vertices[1].uv0;
    mesh.vertices.push_back(vertex({2, 0, 0}, uv));
    mesh.vertices.push_back(vertex({1.5f, 1, 0}, uv));
    mesh.indices.insert(mesh.indices.end(), {1, 4, 5});
    generateTangents(mesh, 0);
    EXPECT_EQ(mesh.vertices.size(), 6u);
    for (size_t corner = 0; corner < 7; ++corner) expectFrame(cornerVertex(mesh, corner), kDiagonal, 1.0f);
    for (size_t corner : {7, 8}) {
        expectOrthonormal(cornerVertex(mesh, corner));
        EXPECT_EQ(cornerVertex(mesh, corner).tangent.w, 1.0f);
    }
}

TEST(TangentDegenerate, AllUvEqualOrNonFiniteUvTrianglesAlone) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const glm::vec2 uv : {glm::vec2(0.25f, 0.75f), glm::vec2(nan, 0.0f)}) {
        TriangleMesh mesh;
        mesh.vertices = {vertex({0, 0, 0}, uv), vertex({1, 0, 0}, uv), vertex({0, 1, 0}, uv)};
        mesh.indices = {0, 1, 2};
        generateTangents(mesh, 0);
        ASSERT_EQ(mesh.vertices.size(), 3u);
        for (const Vertex& v : mesh.vertices) {
            expectOrthonormal(v);
            EXPECT_EQ(v.tangent.w, 1.0f);
        }
    }
}

TEST(TangentDegenerate, ZeroAndNonFiniteNormalsGetUnitTangents) {
    TriangleMesh mesh = square(standardUv);
    mesh.vertices[0].normal = glm::vec3(0.0f);
    mesh.vertices[2].normal = glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (const Vertex& v : mesh.vertices) {
        expectOrthonormal(v);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST(TangentDegenerate, NormalAlongTheUDirection) {
    // The face tangent +X has no part orthogonal to these normals.
    TriangleMesh mesh = square(standardUv);
    for (Vertex& v : mesh.vertices) v.normal = {1, 0, 0};
    generateTangents(mesh, 0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (const Vertex& v : mesh.vertices) expectOrthonormal(v);
}

TEST(TangentWelding, FlatGridKeepsItsVertices) {
    const TriangleMesh original = grid(4, standardUv);
    TriangleMesh mesh = original;
    generateTangents(mesh, 0);
    EXPECT_EQ(mesh.vertices.size(), 25u);
    ASSERT_EQ(mesh.indices.size(), original.indices.size());
    for (size_t corner = 0; corner < mesh.indices.size(); ++corner) {
        EXPECT_EQ(cornerVertex(mesh, corner).position, cornerVertex(original, corner).position) << corner;
        expectFrame(cornerVertex(mesh, corner), {1, 0, 0}, 1.0f);
    }
}

TEST(TangentWelding, IdenticalResultsWeldOtherAttributesKeepVerticesApart) {
    // The square as two triangles of their own: the copies of the diagonal's
    // vertices weld, unless another attribute tells them apart.
    const TriangleMesh indexed = square(standardUv);
    TriangleMesh mesh;
    for (uint32_t index : indexed.indices) {
        mesh.indices.push_back(static_cast<uint32_t>(mesh.vertices.size()));
        mesh.vertices.push_back(indexed.vertices[index]);
    }
    TriangleMesh coloured = mesh;
    coloured.vertices[3].color = {1, 0, 0, 1};  // the second triangle's copy of vertex 0
    generateTangents(mesh, 0);
    generateTangents(coloured, 0);
    EXPECT_EQ(mesh.vertices.size(), 4u);
    EXPECT_EQ(mesh.indices[0], mesh.indices[3]);
    EXPECT_EQ(coloured.vertices.size(), 5u);
    EXPECT_NE(coloured.indices[0], coloured.indices[3]);
    for (const TriangleMesh* m : {&mesh, &coloured})
        for (const Vertex& v : m->vertices) expectFrame(v, {1, 0, 0}, 1.0f);
}

TEST(TangentWelding, IncompleteTrailingTriangleIsDropped) {
    TriangleMesh mesh = square(standardUv);
    mesh.indices.push_back(1);
    generateTangents(mesh, 0);
    EXPECT_EQ(mesh.indices.size(), 6u);
    EXPECT_EQ(mesh.vertices.size(), 4u);

    TriangleMesh empty;
    generateTangents(empty, 0);
    EXPECT_TRUE(empty.vertices.empty());
    EXPECT_TRUE(empty.indices.empty());
}
