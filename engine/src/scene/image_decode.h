#pragma once
// Decodes one encoded PNG or JPEG image from memory into 8-bit RGBA with
// OpenImageIO. Safe to call from several threads at once.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/scene.h"

namespace engine::gltf {

struct EncodedImage {
    const uint8_t* data = nullptr;
    size_t size = 0;
    std::string mimeType;  // hints used when the bytes do not say what they are
    std::string uri;
};

// Why an image could not be decoded, without the file or image name.
class ImageDecodeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Rejects images wider or taller than maxDimension from their header, before
// any pixel is read. Fills width, height and rgba8 (not name).
Image decodeImage(const EncodedImage& encoded, uint32_t maxDimension);

}  // namespace engine::gltf
