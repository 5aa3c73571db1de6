#pragma once
// Procedural meshes, centred on the origin, metres, +Y up.

#include <array>

#include "mesh_data.h"

namespace scenegen {

// One flat rectangle: `normal` faces the viewer, `tangent` is the +u
// direction, the image's up direction is cross(normal, tangent). The texture
// covers it once. `color` is stored only when `withColor` is set.
struct FaceDesc {
    glm::vec3 center{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 tangent{1.0f, 0.0f, 0.0f};
    float width = 1.0f;   // along tangent
    float height = 1.0f;  // along cross(normal, tangent)
};
void appendFace(MeshData& mesh, const FaceDesc& face);
void appendFace(MeshData& mesh, const FaceDesc& face, const glm::vec4& color);

// A rectangle in the XY plane facing +Z.
MeshData makeQuad(float width, float height);

// A rectangle in the XZ plane facing +Y; the image's top edge lies at -Z.
MeshData makeGroundPlane(float sizeX, float sizeZ);

// An axis-aligned box; each face shows the whole texture upright (side
// faces) or with its top edge toward -Z (top face) / +Z (bottom face).
MeshData makeBox(const glm::vec3& size);

// As makeBox, with one COLOR_0 value per face in the order
// +X, -X, +Y, -Y, +Z, -Z.
MeshData makeColoredBox(const glm::vec3& size, const std::array<glm::vec4, 6>& faceColors);

// A UV sphere: u runs once around +Y starting at +Z toward +X, v runs from
// the north pole (v = 0) to the south pole (v = 1).
MeshData makeSphere(float radius, int segments, int rings);

// The inside of a sphere of `radius` around its pole at the origin: the
// concave side faces +Z, toward the sphere's centre at (0, 0, radius), out to
// `halfAngle` (radians) from the pole. u runs around the pole, v outward.
MeshData makeSphericalCap(float radius, float halfAngle, int segments, int rings);

// A torus around +Y: u runs around the ring (as for the sphere), v around the
// tube, starting at the outer equator.
MeshData makeTorus(float ringRadius, float tubeRadius, int ringSegments, int tubeSegments);

}  // namespace scenegen
