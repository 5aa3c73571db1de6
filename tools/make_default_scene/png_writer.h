#pragma once

#include <filesystem>

#include "texture_image.h"

namespace scenegen {

// Writes `image` as a PNG at `path` with OpenImageIO. The file holds only
// the pixels plus, for sRGB images, the sRGB chunk: no time stamp or
// software tag, so identical pixels give identical bytes. Throws
// std::runtime_error on failure.
void writePng(const TextureImage& image, const std::filesystem::path& path);

}  // namespace scenegen
