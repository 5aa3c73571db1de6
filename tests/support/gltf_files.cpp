#include "gltf_files.h"

#include <fstream>

namespace test {
namespace {

// A document whose accessor 0 holds a unit right triangle's positions.
gltf::GltfBuilder trianglePositions() {
    gltf::GltfBuilder g;
    g.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", gltf::kFloat, false,
                  R"("min":[0,0,0],"max":[1,1,0])");
    return g;
}

std::string bounds(const std::vector<engine::Vertex>& vertices) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const engine::Vertex& v : vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    return R"("min":[)" + gltf::number(lo.x) + "," + gltf::number(lo.y) + "," + gltf::number(lo.z) + R"(],"max":[)" +
           gltf::number(hi.x) + "," + gltf::number(hi.y) + "," + gltf::number(hi.z) + "]";
}

}  // namespace

std::filesystem::path writeGltf(const std::filesystem::path& dir, const std::string& name, const std::string& json) {
    std::filesystem::path path = dir / (name + ".gltf");
    std::ofstream(path, std::ios::binary) << json;
    return path;
}

std::filesystem::path writeMeshGltf(const std::filesystem::path& dir, const std::string& name, const MeshGltf& mesh) {
    std::vector<float> positions, normals, uvs, tangents;
    for (const engine::Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        uvs.insert(uvs.end(), {v.uv0.x, v.uv0.y});
        tangents.insert(tangents.end(), {v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w});
    }
    gltf::GltfBuilder g;
    const int position = g.addAccessor(positions, "VEC3", gltf::kFloat, false, bounds(mesh.vertices));
    const int normal = g.addAccessor(normals, "VEC3", gltf::kFloat);
    const int uv = g.addAccessor(uvs, "VEC2", gltf::kFloat);
    std::string attributes = R"("POSITION":)" + std::to_string(position) + R"(,"NORMAL":)" + std::to_string(normal) +
                             R"(,"TEXCOORD_0":)" + std::to_string(uv);
    if (mesh.tangents) attributes += R"(,"TANGENT":)" + std::to_string(g.addAccessor(tangents, "VEC4", gltf::kFloat));
    const int indices = g.addAccessor(mesh.indices, "SCALAR", gltf::kUnsignedShort);
    g.addMesh(attributes, R"("indices":)" + std::to_string(indices) + R"(,"material":0)");
    g.materials = {mesh.materialJson};
    for (size_t i = 0; i < mesh.imageUris.size(); ++i) {
        g.images.push_back(R"({"uri":")" + mesh.imageUris[i] + "\"}");
        g.textures.push_back(R"({"source":)" + std::to_string(i) + "}");
    }
    g.nodes = {R"({"mesh":0})"};
    g.scenes = {R"({"nodes":[0]})"};
    g.extraMembers = R"("scene":0)";
    return writeGltf(dir, name, g.json());
}

gltf::GltfBuilder triangleDocument() {
    gltf::GltfBuilder g = trianglePositions();
    g.addMesh(R"("POSITION":0)");
    g.nodes = {R"({"mesh":0})"};
    g.scenes = {R"({"nodes":[0]})"};
    g.extraMembers = R"("scene":0)";
    return g;
}

std::string triangleGltf() { return triangleDocument().json(); }

std::string mirrorTrianglesGltf(size_t count) {
    gltf::GltfBuilder g = trianglePositions();
    g.materials = {R"({"pbrMetallicRoughness":{"metallicFactor":1,"roughnessFactor":0}})"};
    g.addMesh(R"("POSITION":0)", R"("material":0)");
    std::vector<std::string> roots;
    for (size_t i = 0; i < count; ++i) {
        g.nodes.push_back(R"({"mesh":0,"translation":[)" + gltf::number(1.5 * double(i)) + ",0,0]}");
        roots.push_back(std::to_string(i));
    }
    g.scenes = {R"({"nodes":)" + gltf::array(roots) + "}"};
    g.extraMembers = R"("scene":0)";
    return g.json();
}

}  // namespace test
