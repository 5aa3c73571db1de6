#pragma once
// The analytic grid (analytic_grid.h) as glTF documents: plain, Draco
// compressed (written by draco_grid_encoder) and meshopt compressed. The
// loader tests and the CLI tests both use them.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "gltf_writer.h"

namespace test {

struct DracoGrid {
    std::vector<uint8_t> bytes;
    size_t points = 0;
    size_t faces = 0;
    int positionId = 0, normalId = 0, uvId = 0;
};

// The grid as Draco data: "quantized" (positions, normals, UVs to 14, 10 and
// 12 bits, edgebreaker) or lossless (sequential); written in `dir`.
DracoGrid encodeDracoGrid(bool quantized, const std::filesystem::path& dir);

// One Draco primitive whose accessors have no bufferViews; `required` puts
// the extension in extensionsRequired.
gltf::GltfBuilder dracoDocument(const DracoGrid& grid, bool required = true, int indexType = gltf::kUnsignedShort);

// Every stream in buffer 0 meshopt-compressed, with a fallback buffer 1
// without data: positions plain, indices as TRIANGLES, normals octahedral
// (8-bit, a byte stride of 4) and UVs exponential where `filtered`, plain
// floats otherwise; and an animation of node 0 from no turn (0 s) to a
// quarter turn about Z (1 s) whose times are plain and rotations
// quaternion-filtered.
gltf::GltfBuilder meshoptDocument(bool filtered = true);

// The grid uncompressed.
gltf::GltfBuilder plainGridDocument();

}  // namespace test
