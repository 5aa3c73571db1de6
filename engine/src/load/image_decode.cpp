#include "load/image_decode.h"

#include "reflect/base/huge_pages.h"

#include <algorithm>
#include <memory>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "load/diagnostics.h"

namespace engine::gltf {

namespace {

// Turns the channels read into the first `channels` bytes of every pixel
// into RGBA: grey to RGB, missing alpha to opaque.
void expandToRgba(std::vector<uint8_t>& rgba, int channels) {
    const size_t pixels = rgba.size() / 4;
    uint8_t* p = rgba.data();
    for (size_t i = 0; i < pixels; ++i, p += 4) {
        switch (channels) {
            case 1:
                p[1] = p[2] = p[0];
                p[3] = 255;
                break;
            case 2:
                p[3] = p[1];
                p[1] = p[2] = p[0];
                break;
            case 3: p[3] = 255; break;
            default: break;
        }
    }
}

std::string oiioError(const std::string& message) {
    const std::string line = oneLine(message);
    return line.empty() ? "unknown OpenImageIO error" : line;
}

}  // namespace

Image decodeImage(const EncodedImage& encoded, const ImageHeader& header) {
    // The reader is made by format name and opened once on the bytes,
    // through the proxy (which must outlive the ImageInput). Opening by file
    // name would open the file twice, once to check it, and libjpeg decodes
    // a progressive JPEG whole as it opens it: twice the time, and twice its
    // coefficient buffers.
    OIIO::Filesystem::IOMemReader proxy(encoded.data, encoded.size);
    void* proxyPointer = &proxy;
    OIIO::ImageSpec config;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
    // glTF alpha is straight; OpenImageIO would premultiply PNG alpha.
    config.attribute("oiio:UnassociatedAlpha", 1);
    const bool png = header.format == ImageFormat::Png;
    const std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::create(png ? "png" : "jpeg");
    if (!input) throw ImageDecodeError("cannot be decoded: " + oiioError(OIIO::geterror()));
    OIIO::ImageSpec opened;
    if (!input->open(png ? "image.png" : "image.jpg", opened, config))
        throw ImageDecodeError("cannot be decoded: " + oiioError(input->geterror()));
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width != static_cast<int>(header.width) || spec.height != static_cast<int>(header.height) ||
        spec.depth != 1 || spec.nchannels <= 0)
        throw ImageDecodeError("cannot be decoded: its header does not match its image data");

    Image image;
    image.width = header.width;
    image.height = header.height;
    resizeWithHugePages(image.rgba8, size_t{header.width} * header.height * 4);
    const int channels = std::min(spec.nchannels, 4);
    // The loader already decodes one image per core.
    input->threads(1);
    const OIIO::stride_t pixelStride = 4;
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, image.rgba8.data(), pixelStride,
                           pixelStride * static_cast<OIIO::stride_t>(header.width)))
        throw ImageDecodeError("cannot be decoded: " + oiioError(input->geterror()));
    expandToRgba(image.rgba8, channels);
    return image;
}

}  // namespace engine::gltf
