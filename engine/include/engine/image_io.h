#pragma once
// Image files on disk, through OpenImageIO.

#include <cstdint>
#include <filesystem>
#include <vector>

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

}  // namespace engine
