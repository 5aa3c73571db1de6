#include "mesh_builders.h"

#include <cmath>
#include <functional>
#include <numbers>

namespace scenegen {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 tangent;
};

// Samples a parametric surface on a (columns+1) x (rows+1) grid of (u, v) in
// [0,1]^2 and stitches it into triangles. The seam column is duplicated so
// that u can reach 1. Rows whose vertices all coincide (sphere poles) get only
// the one non-degenerate triangle of each quad.
void appendGrid(MeshData& mesh, int columns, int rows, bool collapsedFirstRow, bool collapsedLastRow,
                const std::function<SurfacePoint(float u, float v)>& surface) {
    const uint32_t base = mesh.vertexCount();
    for (int row = 0; row <= rows; ++row) {
        const float v = static_cast<float>(row) / static_cast<float>(rows);
        for (int column = 0; column <= columns; ++column) {
            const float u = static_cast<float>(column) / static_cast<float>(columns);
            const SurfacePoint p = surface(u, v);
            mesh.positions.push_back(p.position);
            mesh.normals.push_back(p.normal);
            mesh.tangents.emplace_back(p.tangent, 1.0f);
            mesh.uvs.emplace_back(u, v);
        }
    }
    const auto index = [&](int row, int column) {
        return base + static_cast<uint32_t>(row * (columns + 1) + column);
    };
    for (int row = 0; row < rows; ++row) {
        for (int column = 0; column < columns; ++column) {
            // Columns advance along +tangent (screen right) and rows advance
            // down the image, so a, b, c, d run counter-clockwise from the front.
            const uint32_t a = index(row, column);
            const uint32_t b = index(row + 1, column);
            const uint32_t c = index(row + 1, column + 1);
            const uint32_t d = index(row, column + 1);
            if (!(collapsedLastRow && row == rows - 1)) {
                mesh.indices.insert(mesh.indices.end(), {a, b, c});
            }
            if (!(collapsedFirstRow && row == 0)) {
                mesh.indices.insert(mesh.indices.end(), {a, c, d});
            }
        }
    }
}

void appendFaceImpl(MeshData& mesh, const FaceDesc& face, const glm::vec4* color) {
    const glm::vec3 n = glm::normalize(face.normal);
    const glm::vec3 t = glm::normalize(face.tangent);
    const glm::vec3 up = glm::cross(n, t);
    const glm::vec3 halfU = t * (0.5f * face.width);
    const glm::vec3 halfV = up * (0.5f * face.height);

    const uint32_t base = mesh.vertexCount();
    // Image corners in the order top-left, top-right, bottom-right, bottom-left.
    const glm::vec2 uvs[4] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
    for (const glm::vec2& uv : uvs) {
        const float su = uv.x * 2.0f - 1.0f;
        const float sv = 1.0f - uv.y * 2.0f;
        mesh.positions.push_back(face.center + halfU * su + halfV * sv);
        mesh.normals.push_back(n);
        mesh.tangents.emplace_back(t, 1.0f);
        mesh.uvs.push_back(uv);
        if (color != nullptr) {
            mesh.colors.push_back(*color);
        }
    }
    // top-left, bottom-left, bottom-right / top-left, bottom-right, top-right
    mesh.indices.insert(mesh.indices.end(), {base + 0, base + 3, base + 2, base + 0, base + 2, base + 1});
}

std::array<FaceDesc, 6> boxFaces(const glm::vec3& size) {
    const glm::vec3 h = size * 0.5f;
    // Side faces take their tangent as up x normal so the image stands
    // upright; top and bottom faces use +X.
    return {{
        {{h.x, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, size.z, size.y},
        {{-h.x, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, size.z, size.y},
        {{0.0f, h.y, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, size.x, size.z},
        {{0.0f, -h.y, 0.0f}, {0.0f, -1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, size.x, size.z},
        {{0.0f, 0.0f, h.z}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, size.x, size.y},
        {{0.0f, 0.0f, -h.z}, {0.0f, 0.0f, -1.0f}, {-1.0f, 0.0f, 0.0f}, size.x, size.y},
    }};
}

}  // namespace

void appendFace(MeshData& mesh, const FaceDesc& face) { appendFaceImpl(mesh, face, nullptr); }

void appendFace(MeshData& mesh, const FaceDesc& face, const glm::vec4& color) {
    appendFaceImpl(mesh, face, &color);
}

MeshData makeQuad(float width, float height) {
    MeshData mesh;
    appendFace(mesh, {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, width, height});
    return mesh;
}

MeshData makeGroundPlane(float sizeX, float sizeZ) {
    MeshData mesh;
    // cross(+Y, +X) = -Z: the image's top edge lies at the far (-Z) side.
    appendFace(mesh, {{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, sizeX, sizeZ});
    return mesh;
}

MeshData makeBox(const glm::vec3& size) {
    MeshData mesh;
    for (const FaceDesc& face : boxFaces(size)) {
        appendFace(mesh, face);
    }
    return mesh;
}

MeshData makeColoredBox(const glm::vec3& size, const std::array<glm::vec4, 6>& faceColors) {
    MeshData mesh;
    const std::array<FaceDesc, 6> faces = boxFaces(size);
    for (size_t i = 0; i < faces.size(); ++i) {
        appendFace(mesh, faces[i], faceColors[i]);
    }
    return mesh;
}

MeshData makeSphere(float radius, int segments, int rings) {
    MeshData mesh;
    appendGrid(mesh, segments, rings, true, true, [&](float u, float v) {
        const float theta = kTwoPi * u;
        const float phi = std::numbers::pi_v<float> * v;
        // Exact poles keep the collapsed rows on one point.
        const float sinPhi = (v == 0.0f || v == 1.0f) ? 0.0f : std::sin(phi);
        const float cosPhi = v == 0.0f ? 1.0f : (v == 1.0f ? -1.0f : std::cos(phi));
        const glm::vec3 n{std::sin(theta) * sinPhi, cosPhi, std::cos(theta) * sinPhi};
        // d(position)/du, normalised; defined at the poles too.
        const glm::vec3 t{std::cos(theta), 0.0f, -std::sin(theta)};
        return SurfacePoint{n * radius, n, t};
    });
    return mesh;
}

MeshData makeSphericalCap(float radius, float halfAngle, int segments, int rings) {
    MeshData mesh;
    appendGrid(mesh, segments, rings, true, false, [&](float u, float v) {
        const float theta = kTwoPi * u;
        const float polar = halfAngle * v;
        const glm::vec3 fromCentre{std::sin(polar) * std::cos(theta), std::sin(polar) * std::sin(theta),
                                   -std::cos(polar)};
        const glm::vec3 p = glm::vec3(0.0f, 0.0f, radius) + fromCentre * radius;
        // d(position)/du, normalised; defined at the pole too.
        const glm::vec3 t{-std::sin(theta), std::cos(theta), 0.0f};
        return SurfacePoint{p, -fromCentre, t};
    });
    return mesh;
}

MeshData makeTorus(float ringRadius, float tubeRadius, int ringSegments, int tubeSegments) {
    MeshData mesh;
    appendGrid(mesh, ringSegments, tubeSegments, false, false, [&](float u, float v) {
        const float theta = kTwoPi * u;
        // The tube angle decreases with v so that v runs down the image when
        // the tangent (+u) points right, as on the sphere.
        const float phi = -kTwoPi * v;
        const glm::vec3 radial{std::sin(theta), 0.0f, std::cos(theta)};
        const glm::vec3 n = radial * std::cos(phi) + glm::vec3(0.0f, std::sin(phi), 0.0f);
        const glm::vec3 p = radial * ringRadius + n * tubeRadius;
        const glm::vec3 t{std::cos(theta), 0.0f, -std::sin(theta)};
        return SurfacePoint{p, n, t};
    });
    return mesh;
}

}  // namespace scenegen
