#pragma once
// Image files on disk: PNG and JPEG through libpng and libjpeg-turbo, every
// other format OpenImageIO knows (EXR, Radiance HDR, TIFF, ...) through the
// libreflect_oiio module, loaded only when such a file is met.

#include <cstdint>
#include <filesystem>
#include <string>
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

// The temporary file writeImage is writing at this moment, or "" when none:
// what a signal handler removes before the process ends (reading it is
// async-signal-safe, from any thread). Built-in formats are written without
// a name until complete where the file system allows (O_TMPFILE), so an
// interrupted write mostly has nothing to remove. For one writer at a time.
const char* imageBeingWritten();

// Why writeImage cannot write the format of this path's extension (unknown,
// or needing the image module, which is missing), or empty where it can.
std::string imageFormatProblem(const std::filesystem::path& path);
// Why a file cannot be written whole to `path` through a temporary file
// renamed over it: its directory is missing, or it exists as something
// other than a regular file (a FIFO or a device, which the rename would
// replace; a folder); empty where it can.
std::string fileTargetProblem(const std::filesystem::path& path);
// Why writeImage cannot write `path`: fileTargetProblem, or its format
// (imageFormatProblem); empty where it can.
std::string imageTargetProblem(const std::filesystem::path& path);

// Any of those images, as 8-bit RGBA; larger than maxDimension on a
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
