#pragma once
// What the built-in image codecs share: where decoded pixels go, and how a
// codec says that bytes cannot be decoded.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace engine {

// Why bytes cannot be decoded or encoded, without the file's name.
class ImageCodecError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Refuses an image larger than maxDimension on a side, from its header.
inline void checkImageSize(uint32_t width, uint32_t height, uint32_t maxDimension) {
    if (width > maxDimension || height > maxDimension)
        throw ImageCodecError("it is " + std::to_string(width) + "x" + std::to_string(height) + " pixels, more than the " +
                              std::to_string(maxDimension) + " allowed per side");
}

// Called once a decoder knows the image's size, before it decodes a pixel;
// returns where width x height 8-bit RGBA pixels go (rows top to bottom,
// tightly packed). It throws to refuse the size.
using RgbaDestination = std::function<uint8_t*(uint32_t width, uint32_t height)>;

}  // namespace engine
