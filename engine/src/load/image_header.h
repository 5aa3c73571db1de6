#pragma once
// The format and size of an encoded image, read from its first bytes without
// decoding anything, so that a file's images can be checked before any pixel
// memory is taken.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace engine::gltf {

struct EncodedImage {
    const uint8_t* data = nullptr;
    size_t size = 0;
    std::string mimeType;  // hints used when the bytes do not say what they are
    std::string uri;
};

// Why an image cannot be used, without the file or image name.
class ImageDecodeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// glTF 2.0 allows PNG and JPEG, EXT_texture_webp adds WebP; other decoders
// are kept away from untrusted bytes.
enum class ImageFormat { Png, Jpeg, WebP };

struct ImageHeader {
    ImageFormat format = ImageFormat::Png;
    uint32_t width = 0;
    uint32_t height = 0;
    // The fewest encoded bytes that can hold width x height pixels: an image
    // with fewer claims pixel memory its data cannot fill.
    uint64_t leastEncodedBytes = 0;
};

// The format from the bytes' signature, else from the mime type or the URI's
// extension; the size from PNG's IHDR, JPEG's frame header or WebP's first
// chunk (VP8, VP8L or VP8X).
ImageHeader readImageHeader(const EncodedImage& encoded);

}  // namespace engine::gltf
