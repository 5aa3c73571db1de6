#pragma once
// Image files on disk, through OpenImageIO.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

// 8-bit RGBA pixels, rows top to bottom, tightly packed.
struct Pixels {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;

    const uint8_t* at(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// Writes the image whole or not at all: into a temporary file beside the
// target, renamed over it once complete. The format follows the extension
// (.png, .jpg, .tif, .exr, ...); alpha is kept only where `keepAlpha`.
void writeImage(const std::filesystem::path& path, const Pixels& pixels, bool keepAlpha = false);

// Whether writeImage knows the format of this path's extension.
bool canWriteImage(const std::filesystem::path& path);

// Any image OpenImageIO reads, as 8-bit RGBA; larger than maxDimension on a
// side is an error, found from the header before any pixels are read.
Pixels readImage(const std::filesystem::path& path, uint32_t maxDimension = 16384);

// Linear radiance, RGBA, rows top to bottom: environments at full range.
struct RadianceImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<glm::vec4> rgba;
};
// An sRGB-encoded byte in linear light.
float srgbByteToLinear(uint8_t value);

// The largest radiance kept (half float's largest finite value).
constexpr float kMaxRadiance = 65504.0f;

// As readImage, but in linear light: float files (HDR, EXR) as they are,
// integer files decoded from sRGB. Every value comes out finite and
// non-negative, and no texel brighter than kMaxRadiance (a brighter one is
// scaled down as a whole, keeping its hue).
RadianceImage readRadianceImage(const std::filesystem::path& path, uint32_t maxDimension = 16384);

}  // namespace engine
