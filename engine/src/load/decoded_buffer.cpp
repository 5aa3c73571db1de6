#include "load/decoded_buffer.h"

namespace engine::gltf {

int DecodedBuffer::addView(size_t size, int byteStride) {
    if (buffer_ < 0) {
        buffer_ = static_cast<int>(model_.buffers.size());
        model_.buffers.emplace_back().name = "decoded";
    }
    std::vector<unsigned char>& data = model_.buffers[static_cast<size_t>(buffer_)].data;
    const size_t offset = (data.size() + 15) / 16 * 16;
    data.resize(offset + size);
    tinygltf::BufferView& view = model_.bufferViews.emplace_back();
    view.buffer = buffer_;
    view.byteOffset = offset;
    view.byteLength = size;
    view.byteStride = static_cast<size_t>(byteStride);
    return static_cast<int>(model_.bufferViews.size() - 1);
}

std::span<uint8_t> DecodedBuffer::bytes(int view) {
    const tinygltf::BufferView& v = model_.bufferViews[static_cast<size_t>(view)];
    return {model_.buffers[static_cast<size_t>(v.buffer)].data.data() + v.byteOffset, v.byteLength};
}

}  // namespace engine::gltf
