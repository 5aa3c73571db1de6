#include "load/image_header.h"

#include <cctype>
#include <cstring>
#include <optional>
#include <string_view>

namespace engine::gltf {

namespace {

std::optional<ImageFormat> formatFromBytes(const uint8_t* data, size_t size) {
    static constexpr uint8_t kPng[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    static constexpr uint8_t kJpeg[] = {0xff, 0xd8, 0xff};
    if (size >= sizeof(kPng) && std::memcmp(data, kPng, sizeof(kPng)) == 0) return ImageFormat::Png;
    if (size >= sizeof(kJpeg) && std::memcmp(data, kJpeg, sizeof(kJpeg)) == 0) return ImageFormat::Jpeg;
    if (size >= 12 && std::memcmp(data, "RIFF", 4) == 0 && std::memcmp(data + 8, "WEBP", 4) == 0)
        return ImageFormat::WebP;
    return std::nullopt;
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::optional<ImageFormat> formatFromHints(const std::string& mimeType, const std::string& uri) {
    const std::string mime = lowercase(mimeType);
    if (mime == "image/png") return ImageFormat::Png;
    if (mime == "image/jpeg") return ImageFormat::Jpeg;
    if (mime == "image/webp") return ImageFormat::WebP;
    const std::string path = lowercase(uri.substr(0, uri.find_first_of("?#")));
    const auto endsWith = [&](std::string_view suffix) {
        return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (endsWith(".png")) return ImageFormat::Png;
    if (endsWith(".jpg") || endsWith(".jpeg")) return ImageFormat::Jpeg;
    if (endsWith(".webp")) return ImageFormat::WebP;
    return std::nullopt;
}

uint32_t bigEndian(const uint8_t* p, int bytes) {
    uint32_t value = 0;
    for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
    return value;
}

// The fewest bytes that hold `header`'s rows of `bitsPerPixel` (each with a
// filter byte, as PNG has them), compressed at most `maxRatio` times.
uint64_t leastBytes(const ImageHeader& header, uint32_t bitsPerPixel, uint64_t maxRatio) {
    const uint64_t rowBytes = 1 + (uint64_t{header.width} * bitsPerPixel + 7) / 8;
    return uint64_t{header.height} * rowBytes / maxRatio;
}

// Bits per pixel of PNG colour type `colourType` at `bitDepth` (0: unknown).
uint32_t pngBitsPerPixel(uint8_t colourType, uint8_t bitDepth) {
    const uint32_t channels = colourType == 0 ? 1 : colourType == 2 ? 3 : colourType == 3 ? 1
                            : colourType == 4 ? 2 : colourType == 6 ? 4 : 0;
    return channels * bitDepth;
}

// PNG: the signature, then IHDR (length, type, width, height, bit depth,
// colour type) as the first chunk. Deflate expands at most 1032 times: the
// file holds at least a 1032nd of its filtered rows.
void readPngSize(const uint8_t* data, size_t size, ImageHeader& header) {
    if (size < 26 || std::memcmp(data + 12, "IHDR", 4) != 0) throw ImageDecodeError("cannot be decoded: no PNG header");
    header.width = bigEndian(data + 16, 4);
    header.height = bigEndian(data + 20, 4);
    constexpr uint64_t kDeflateMaxRatio = 1032;
    const uint32_t bits = pngBitsPerPixel(data[25], data[24]);
    header.leastEncodedBytes = leastBytes(header, bits > 0 ? bits : 1, kDeflateMaxRatio);
}

// JPEG: segments (0xFF, marker, big-endian length counting itself) up to a
// start-of-frame marker, which holds precision, height, width.
void readJpegSize(const uint8_t* data, size_t size, ImageHeader& header) {
    size_t pos = 2;  // after SOI
    while (pos + 4 <= size) {
        if (data[pos] != 0xff) break;
        const uint8_t marker = data[pos + 1];
        if (marker == 0xff) {  // fill byte before a marker
            ++pos;
            continue;
        }
        if (marker == 0xd8 || marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {  // no length
            pos += 2;
            continue;
        }
        if (marker == 0xd9 || marker == 0xda) break;  // end of image, start of scan: no frame
        const uint32_t length = bigEndian(data + pos + 2, 2);
        if (length < 2) break;
        const bool startOfFrame =
            marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
        if (startOfFrame) {
            if (length < 7 || pos + 9 > size) break;
            header.height = bigEndian(data + pos + 5, 2);
            header.width = bigEndian(data + pos + 7, 2);
            return;
        }
        pos += 2 + length;
    }
    throw ImageDecodeError("cannot be decoded: no JPEG frame header");
}

uint32_t littleEndian(const uint8_t* p, int bytes) {
    uint32_t value = 0;
    for (int i = bytes - 1; i >= 0; --i) value = (value << 8) | p[i];
    return value;
}

// WebP (RIFF container): the first chunk after "WEBP" is VP8 (lossy: a frame
// tag, the start code 9d 01 2a, 14-bit width and height), VP8L (lossless:
// the signature 0x2f, then width - 1 and height - 1 in 14 bits each) or VP8X
// (extended: flags, then the canvas's width - 1 and height - 1 in 24 bits).
void readWebpSize(const uint8_t* data, size_t size, ImageHeader& header) {
    static constexpr uint8_t kStartCode[] = {0x9d, 0x01, 0x2a};
    if (size >= 30 && std::memcmp(data + 12, "VP8 ", 4) == 0 && std::memcmp(data + 23, kStartCode, 3) == 0) {
        header.width = littleEndian(data + 26, 2) & 0x3fff;
        header.height = littleEndian(data + 28, 2) & 0x3fff;
    } else if (size >= 25 && std::memcmp(data + 12, "VP8L", 4) == 0 && data[20] == 0x2f) {
        const uint32_t bits = littleEndian(data + 21, 4);
        header.width = (bits & 0x3fff) + 1;
        header.height = ((bits >> 14) & 0x3fff) + 1;
    } else if (size >= 30 && std::memcmp(data + 12, "VP8X", 4) == 0) {
        header.width = littleEndian(data + 24, 3) + 1;
        header.height = littleEndian(data + 27, 3) + 1;
    } else {
        throw ImageDecodeError("cannot be decoded: no WebP image header");
    }
}

}  // namespace

ImageHeader readImageHeader(const EncodedImage& encoded) {
    if (encoded.data == nullptr || encoded.size == 0) throw ImageDecodeError("has no image data");
    std::optional<ImageFormat> format = formatFromBytes(encoded.data, encoded.size);
    if (!format) format = formatFromHints(encoded.mimeType, encoded.uri);
    if (!format) throw ImageDecodeError("is not a PNG, JPEG or WebP image");
    ImageHeader header;
    header.format = *format;
    switch (header.format) {
        case ImageFormat::Png: readPngSize(encoded.data, encoded.size, header); break;
        case ImageFormat::Jpeg:
            readJpegSize(encoded.data, encoded.size, header);
            // Huffman coding spends at least 2 bits on each 8x8 block of each
            // component, about 1/170 of a byte a pixel even with chroma
            // subsampled; a quarter of that, for arithmetic coding's gains.
            header.leastEncodedBytes = leastBytes(header, 8, 680);
            break;
        case ImageFormat::WebP: readWebpSize(encoded.data, encoded.size, header); break;
    }
    if (header.width == 0 || header.height == 0) throw ImageDecodeError("has a zero width or height");
    return header;
}

}  // namespace engine::gltf
