#include "load/image_decode.h"

#include <algorithm>
#include <span>
#include <string>

#include "reflect/base/fault_injection.h"
#include "image/jpeg_codec.h"
#include "image/image_module.h"
#include "image/png_codec.h"
#include "reflect/base/huge_pages.h"

namespace engine::gltf {

namespace {

// WebP, which has no codec of the engine's own, through libreflect_oiio.
template <typename Destination>
void decodeThroughModule(std::span<const uint8_t> bytes, Destination& destination) {
    const char* why = nullptr;
    const ReflectImageModule* module = findImageModule(&why);
    if (!module) throw ImageDecodeError(std::string("cannot be decoded: ") + why);
    struct Context {
        Destination* destination;
        std::string refused;
    } context{&destination, {}};
    const ReflectImageAllocate allocate = [](void* opaque, uint32_t width, uint32_t height, int) -> void* {
        auto* c = static_cast<Context*>(opaque);
        try {
            return (*c->destination)(width, height);
        } catch (const ImageDecodeError& e) {
            c->refused = e.what();
            return nullptr;
        }
    };
    char error[512] = {};
    if (module->readMemory(bytes.data(), bytes.size(), "webp", &context, allocate, error, sizeof error) != 0)
        throw ImageDecodeError(!context.refused.empty() ? context.refused : std::string("cannot be decoded: ") + error);
}

}  // namespace

Image decodeImage(const EncodedImage& encoded, const ImageHeader& header) {
    if (faultInjected(Fault::ImageDecode)) throw ImageDecodeError("cannot be decoded: an injected fault");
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
        switch (header.format) {
            case ImageFormat::Png: decodePng(bytes, maxDimension, destination); break;
            case ImageFormat::Jpeg: decodeJpeg(bytes, maxDimension, destination); break;
            case ImageFormat::WebP: decodeThroughModule(bytes, destination); break;
        }
    } catch (const ImageCodecError& e) {
        throw ImageDecodeError(std::string("cannot be decoded: ") + e.what());
    }
    return image;
}

}  // namespace engine::gltf
