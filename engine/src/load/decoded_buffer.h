#pragma once
// A buffer the loader adds to a parsed document to hold what it decodes
// (Draco meshes, meshopt bufferViews), so that the rest of the loader reads
// decoded data through ordinary bufferViews and accessors.

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <span>

namespace engine::gltf {

class DecodedBuffer {
public:
    explicit DecodedBuffer(tinygltf::Model& model) : model_(model) {}

    // Appends `size` zero bytes at a 16-byte boundary of the buffer (created
    // at the first call) and returns the bufferView's index; `bytes(view)`
    // is where the decoder writes.
    int addView(size_t size, int byteStride);
    std::span<uint8_t> bytes(int view);

private:
    tinygltf::Model& model_;
    int buffer_ = -1;
};

}  // namespace engine::gltf
