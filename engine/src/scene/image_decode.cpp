#include "scene/image_decode.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>
#include <memory>
#include <string_view>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "scene/diagnostics.h"

namespace engine::gltf {

namespace {

// glTF 2.0 allows PNG and JPEG; other readers are kept away from untrusted bytes.
enum class Format { Unknown, Png, Jpeg };

Format formatFromBytes(const uint8_t* data, size_t size) {
    static constexpr uint8_t kPng[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    static constexpr uint8_t kJpeg[] = {0xff, 0xd8, 0xff};
    if (size >= sizeof(kPng) && std::memcmp(data, kPng, sizeof(kPng)) == 0) return Format::Png;
    if (size >= sizeof(kJpeg) && std::memcmp(data, kJpeg, sizeof(kJpeg)) == 0) return Format::Jpeg;
    return Format::Unknown;
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

Format formatFromHints(const std::string& mimeType, const std::string& uri) {
    const std::string mime = lowercase(mimeType);
    if (mime == "image/png") return Format::Png;
    if (mime == "image/jpeg") return Format::Jpeg;
    const std::string path = lowercase(uri.substr(0, uri.find_first_of("?#")));
    const auto endsWith = [&](std::string_view suffix) {
        return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (endsWith(".png")) return Format::Png;
    if (endsWith(".jpg") || endsWith(".jpeg")) return Format::Jpeg;
    return Format::Unknown;
}

// Turns the channels read into the first `channels` bytes of every pixel
// into RGBA: grey to RGB, missing alpha to opaque.
void expandToRgba(std::vector<uint8_t>& rgba, int channels) {
    const size_t pixels = rgba.size() / 4;
    uint8_t* p = rgba.data();
    for (size_t i = 0; i < pixels; ++i, p += 4) {
        switch (channels) {
            case 1: p[1] = p[2] = p[0]; p[3] = 255; break;
            case 2: p[3] = p[1]; p[1] = p[2] = p[0]; break;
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

Image decodeImage(const EncodedImage& encoded, uint32_t maxDimension) {
    if (encoded.data == nullptr || encoded.size == 0) throw ImageDecodeError("has no image data");
    Format format = formatFromBytes(encoded.data, encoded.size);
    if (format == Format::Unknown) format = formatFromHints(encoded.mimeType, encoded.uri);
    if (format == Format::Unknown) throw ImageDecodeError("is not a PNG or JPEG image");

    // OpenImageIO picks its reader from the name's extension and reads the
    // bytes through the proxy, which must outlive the ImageInput.
    OIIO::Filesystem::IOMemReader proxy(encoded.data, encoded.size);
    void* proxyPointer = &proxy;
    OIIO::ImageSpec config;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
    // glTF alpha is straight; OpenImageIO would premultiply PNG alpha.
    config.attribute("oiio:UnassociatedAlpha", 1);
    const std::string name = format == Format::Png ? "image.png" : "image.jpg";
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(name, &config);
    if (!input) throw ImageDecodeError("cannot be decoded: " + oiioError(OIIO::geterror()));

    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1 || spec.nchannels <= 0)
        throw ImageDecodeError("has an invalid size or channel count");
    const auto width = static_cast<uint32_t>(spec.width);
    const auto height = static_cast<uint32_t>(spec.height);
    if (width > maxDimension || height > maxDimension)
        throw ImageDecodeError("is " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixels, more than the " + std::to_string(maxDimension) + " allowed per side");

    Image image;
    image.width = width;
    image.height = height;
    image.rgba8.resize(size_t{width} * height * 4);
    const int channels = std::min(spec.nchannels, 4);
    // The loader already decodes one image per core.
    input->threads(1);
    const OIIO::stride_t pixelStride = 4;
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, image.rgba8.data(), pixelStride,
                           pixelStride * static_cast<OIIO::stride_t>(width)))
        throw ImageDecodeError("cannot be decoded: " + oiioError(input->geterror()));
    expandToRgba(image.rgba8, channels);
    return image;
}

}  // namespace engine::gltf
