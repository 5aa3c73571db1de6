#include "mesh_gltf.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "gltf_writer.h"
#include "test_support.h"

namespace test {

std::filesystem::path writeMeshGltf(const std::filesystem::path& dir, const std::string& name, const MeshGltf& mesh) {
    // One buffer: positions, normals, uvs, [tangents], indices; every view 4-byte aligned.
    std::vector<uint8_t> bytes;
    std::vector<std::pair<size_t, size_t>> views;  // offset, length
    auto append = [&](const void* data, size_t size) {
        views.push_back({bytes.size(), size});
        bytes.resize(bytes.size() + size);
        std::memcpy(bytes.data() + views.back().first, data, size);
        bytes.resize((bytes.size() + 3) & ~size_t(3));
    };
    std::vector<float> positions, normals, uvs, tangents;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const engine::Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        uvs.insert(uvs.end(), {v.uv0.x, v.uv0.y});
        tangents.insert(tangents.end(), {v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w});
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    append(positions.data(), positions.size() * 4);
    append(normals.data(), normals.size() * 4);
    append(uvs.data(), uvs.size() * 4);
    if (mesh.tangents) append(tangents.data(), tangents.size() * 4);
    append(mesh.indices.data(), mesh.indices.size() * 2);

    const size_t n = mesh.vertices.size();
    std::ostringstream j;
    j << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" << bytes.size()
      << R"(,"uri":")" << gltf::dataUri(bytes) << R"("}],)";
    j << R"("bufferViews":[)";
    for (size_t i = 0; i < views.size(); ++i)
        j << (i ? "," : "") << R"({"buffer":0,"byteOffset":)" << views[i].first << R"(,"byteLength":)" << views[i].second << "}";
    j << R"(],"accessors":[)";
    j << R"({"bufferView":0,"componentType":5126,"count":)" << n << R"(,"type":"VEC3","min":[)" << lo.x << "," << lo.y
      << "," << lo.z << "],\"max\":[" << hi.x << "," << hi.y << "," << hi.z << "]},";
    j << R"({"bufferView":1,"componentType":5126,"count":)" << n << R"(,"type":"VEC3"},)";
    j << R"({"bufferView":2,"componentType":5126,"count":)" << n << R"(,"type":"VEC2"},)";
    const int indexView = mesh.tangents ? 4 : 3;
    if (mesh.tangents) j << R"({"bufferView":3,"componentType":5126,"count":)" << n << R"(,"type":"VEC4"},)";
    j << R"({"bufferView":)" << indexView << R"(,"componentType":5123,"count":)" << mesh.indices.size()
      << R"(,"type":"SCALAR"}],)";
    j << R"("images":[)";
    for (size_t i = 0; i < mesh.imageUris.size(); ++i) j << (i ? "," : "") << R"({"uri":")" << mesh.imageUris[i] << R"("})";
    j << R"(],"textures":[)";
    for (size_t i = 0; i < mesh.imageUris.size(); ++i) j << (i ? "," : "") << R"({"source":)" << i << "}";
    j << R"(],"materials":[)" << mesh.materialJson << "],";
    j << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2)"
      << (mesh.tangents ? R"(,"TANGENT":3)" : "") << R"(},"indices":)" << (mesh.tangents ? 4 : 3)
      << R"(,"material":0}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
    if (mesh.imageUris.empty()) {
        std::string s = j.str();
        for (const char* empty : {R"("images":[],)", R"("textures":[],)"}) s.erase(s.find(empty), std::strlen(empty));
        return writeGltf(dir, name, s);
    }
    return writeGltf(dir, name, j.str());
}

}  // namespace test
