#include "load/image_decode.h"

#include <algorithm>
#include <span>
#include <string>

#include "image/jpeg_codec.h"
#include "image/png_codec.h"
#include "reflect/base/huge_pages.h"

namespace engine::gltf {

Image decodeImage(const EncodedImage& encoded, const ImageHeader& header) {
    Image image;
    const auto destination = [&](uint32_t width, uint32_t height) {
        if (width != header.width || height != header.height)
            throw ImageDecodeError("cannot be decoded: its header does not match its image data");
        image.width = width;
        image.height = height;
        resizeWithHugePages(image.rgba8, size_t{width} * height * 4);
        return image.rgba8.data();
    };
    const std::span<const uint8_t> bytes(encoded.data, encoded.size);
    const uint32_t maxDimension = std::max(header.width, header.height);
    try {
        if (header.format == ImageFormat::Png)
            decodePng(bytes, maxDimension, destination);
        else
            decodeJpeg(bytes, maxDimension, destination);
    } catch (const ImageCodecError& e) {
        throw ImageDecodeError(std::string("cannot be decoded: ") + e.what());
    }
    return image;
}

}  // namespace engine::gltf
