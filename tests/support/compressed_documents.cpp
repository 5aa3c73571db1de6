#include "compressed_documents.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <meshoptimizer.h>

#include "analytic_grid.h"

namespace test {

using namespace gltf;

namespace {

constexpr float kSqrtHalf = 0.70710678f;

template <typename T>
std::vector<uint8_t> encodeVertices(const std::vector<T>& elements, size_t stride) {
    const size_t count = elements.size() * sizeof(T) / stride;
    std::vector<uint8_t> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), elements.data(), count, stride));
    return out;
}

// A bufferView of `count` x `stride` bytes whose data is `encoded` (in buffer
// 0, after the fallback's bytes) and whose own bytes are in `fallbackBuffer`.
int addMeshoptView(GltfBuilder& g, const std::vector<uint8_t>& encoded, size_t count, size_t stride,
                   const std::string& mode, const std::string& filter, size_t& fallbackOffset, int fallbackBuffer,
                   bool withStride) {
    const size_t offset = g.bin.append(encoded);
    std::string view = R"({"buffer":)" + std::to_string(fallbackBuffer) + R"(,"byteOffset":)" +
                       std::to_string(fallbackOffset) + R"(,"byteLength":)" + std::to_string(count * stride);
    if (withStride) view += R"(,"byteStride":)" + std::to_string(stride);
    view += R"(,"extensions":{"EXT_meshopt_compression":{"buffer":0,"byteOffset":)" + std::to_string(offset) +
            R"(,"byteLength":)" + std::to_string(encoded.size()) + R"(,"byteStride":)" + std::to_string(stride) +
            R"(,"count":)" + std::to_string(count) + R"(,"mode":")" + mode + "\"" +
            (filter.empty() ? "" : R"(,"filter":")" + filter + "\"") + "}}}";
    g.bufferViews.push_back(view);
    fallbackOffset += (count * stride + 15) / 16 * 16;
    return int(g.bufferViews.size() - 1);
}

}  // namespace

DracoGrid encodeDracoGrid(bool quantized, const std::filesystem::path& dir) {
    const std::filesystem::path out = dir / "grid.drc";
    const std::string command =
        std::string(REFLECT_DRACO_GRID_ENCODER) + (quantized ? " quantized '" : " lossless '") + out.string() + "'";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    unsigned points = 0, faces = 0, position = 0, normal = 0, uv = 0;
    const int read = std::fscanf(pipe, "%u %u %u %u %u", &points, &faces, &position, &normal, &uv);
    if (pclose(pipe) != 0 || read != 5) throw std::runtime_error(command + " failed");
    DracoGrid grid;
    std::ifstream in(out, std::ios::binary);
    grid.bytes.assign(std::istreambuf_iterator<char>(in), {});
    grid.points = points;
    grid.faces = faces;
    grid.positionId = int(position);
    grid.normalId = int(normal);
    grid.uvId = int(uv);
    return grid;
}

GltfBuilder dracoDocument(const DracoGrid& grid, bool required, int indexType) {
    GltfBuilder g;
    const size_t offset = g.bin.append(grid.bytes);
    const int view = g.addView(offset, grid.bytes.size());
    const int position = g.addAccessorJson(-1, kFloat, grid.points, "VEC3");
    const int normal = g.addAccessorJson(-1, kFloat, grid.points, "VEC3");
    const int uv = g.addAccessorJson(-1, kFloat, grid.points, "VEC2");
    const int indices = g.addAccessorJson(-1, indexType, grid.faces * 3, "SCALAR");
    g.addMesh(R"("POSITION":)" + std::to_string(position) + R"(,"NORMAL":)" + std::to_string(normal) +
                  R"(,"TEXCOORD_0":)" + std::to_string(uv),
              R"("indices":)" + std::to_string(indices) +
                  R"(,"extensions":{"KHR_draco_mesh_compression":{"bufferView":)" + std::to_string(view) +
                  R"(,"attributes":{"POSITION":)" + std::to_string(grid.positionId) + R"(,"NORMAL":)" +
                  std::to_string(grid.normalId) + R"(,"TEXCOORD_0":)" + std::to_string(grid.uvId) + "}}}");
    g.nodes = {R"({"mesh":0})"};
    g.extraMembers = required ? R"("extensionsUsed":["KHR_draco_mesh_compression"],)"
                                R"("extensionsRequired":["KHR_draco_mesh_compression"])"
                              : R"("extensionsUsed":["KHR_draco_mesh_compression"])";
    return g;
}

GltfBuilder meshoptDocument(bool filtered) {
    const std::vector<glm::vec3> corners = gridCorners();
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    for (glm::vec3 p : corners) {
        normals.push_back(gridNormalAt(p));
        uvs.push_back(gridUvAt(p));
    }
    const size_t count = corners.size();
    const std::vector<uint32_t> indices = gridIndices();
    std::vector<uint8_t> encodedIndices(meshopt_encodeIndexBufferBound(indices.size(), count));
    encodedIndices.resize(
        meshopt_encodeIndexBuffer(encodedIndices.data(), encodedIndices.size(), indices.data(), indices.size()));

    GltfBuilder g;
    size_t fallback = 0;
    const int position = addMeshoptView(g, encodeVertices(corners, 12), count, 12, "ATTRIBUTES", "", fallback, 1, true);
    int normal = -1, uv = -1;
    if (filtered) {
        std::vector<float> xyzw;  // the octahedral filter keeps W as it is
        for (glm::vec3 n : normals) xyzw.insert(xyzw.end(), {n.x, n.y, n.z, 1.0f});
        std::vector<int8_t> octahedral(count * 4);
        meshopt_encodeFilterOct(octahedral.data(), count, 4, 8, xyzw.data());
        std::vector<uint32_t> exponential(count * 2);
        meshopt_encodeFilterExp(exponential.data(), count * 2, 4, 15, &uvs[0].x);
        normal =
            addMeshoptView(g, encodeVertices(octahedral, 4), count, 4, "ATTRIBUTES", "OCTAHEDRAL", fallback, 1, true);
        uv =
            addMeshoptView(g, encodeVertices(exponential, 8), count, 8, "ATTRIBUTES", "EXPONENTIAL", fallback, 1, true);
    } else {
        normal = addMeshoptView(g, encodeVertices(normals, 12), count, 12, "ATTRIBUTES", "", fallback, 1, true);
        uv = addMeshoptView(g, encodeVertices(uvs, 8), count, 8, "ATTRIBUTES", "", fallback, 1, true);
    }
    const int index = addMeshoptView(g, encodedIndices, indices.size(), 2, "TRIANGLES", "", fallback, 1, false);
    // No turn, then a quarter turn about Z.
    const std::vector<float> times = {0.0f, 1.0f};
    const std::vector<float> rotations = {0, 0, 0, 1, 0, 0, kSqrtHalf, kSqrtHalf};
    std::vector<int16_t> quaternions(8);
    meshopt_encodeFilterQuat(quaternions.data(), 2, 8, 12, rotations.data());
    const int time = addMeshoptView(g, encodeVertices(times, 4), 2, 4, "ATTRIBUTES", "", fallback, 1, false);
    const int rotation =
        addMeshoptView(g, encodeVertices(quaternions, 8), 2, 8, "ATTRIBUTES", "QUATERNION", fallback, 1, false);
    g.moreBuffers = {R"({"byteLength":)" + std::to_string(fallback) +
                     R"(,"extensions":{"EXT_meshopt_compression":{"fallback":true}}})"};
    g.addAccessorJson(position, kFloat, count, "VEC3", false, R"("min":[0,0,0],"max":[1,1,0])");
    if (filtered)
        g.addAccessorJson(normal, kByte, count, "VEC3", true);
    else
        g.addAccessorJson(normal, kFloat, count, "VEC3");
    g.addAccessorJson(uv, kFloat, count, "VEC2");
    g.addAccessorJson(index, kUnsignedShort, indices.size(), "SCALAR");
    g.addAccessorJson(time, kFloat, 2, "SCALAR", false, R"("min":[0],"max":[1])");
    g.addAccessorJson(rotation, kShort, 2, "VEC4", true);
    g.addMesh(R"("POSITION":0,"NORMAL":1,"TEXCOORD_0":2)", R"("indices":3)");
    g.nodes = {R"({"mesh":0})"};
    g.animations = {
        R"({"samplers":[{"input":4,"output":5}],"channels":[{"sampler":0,"target":{"node":0,"path":"rotation"}}]})"};
    g.extraMembers = R"("extensionsUsed":["EXT_meshopt_compression","KHR_mesh_quantization"],)"
                     R"("extensionsRequired":["EXT_meshopt_compression","KHR_mesh_quantization"])";
    return g;
}

GltfBuilder plainGridDocument() {
    std::vector<float> positions, normals, uvs;
    for (glm::vec3 p : gridCorners()) {
        const glm::vec3 n = gridNormalAt(p);
        const glm::vec2 t = gridUvAt(p);
        positions.insert(positions.end(), {p.x, p.y, p.z});
        normals.insert(normals.end(), {n.x, n.y, n.z});
        uvs.insert(uvs.end(), {t.x, t.y});
    }
    std::vector<uint16_t> indices;
    for (uint32_t i : gridIndices()) indices.push_back(uint16_t(i));
    GltfBuilder g;
    g.addAccessor(positions, "VEC3", kFloat, false, R"("min":[0,0,0],"max":[1,1,0])");
    g.addAccessor(normals, "VEC3", kFloat);
    g.addAccessor(uvs, "VEC2", kFloat);
    g.addAccessor(indices, "SCALAR", kUnsignedShort);
    g.addMesh(R"("POSITION":0,"NORMAL":1,"TEXCOORD_0":2)", R"("indices":3)");
    g.nodes = {R"({"mesh":0})"};
    return g;
}

}  // namespace test
