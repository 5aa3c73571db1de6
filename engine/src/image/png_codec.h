#pragma once
// PNG through libpng: every bit depth and colour type in, 8-bit RGBA out.

#include <cstdio>
#include <span>

#include "image/codec.h"
#include "reflect/image/image_io.h"

namespace engine {

// 16-bit channels are rounded to 8 bits, grey fills RGB, a palette and a
// transparent colour become RGBA, missing alpha is opaque; gamma chunks are
// ignored (glTF's colour textures are sRGB, its data textures linear).
// Images wider or taller than maxDimension are refused from the header.
// Throws ImageCodecError, or what `destination` throws.
void decodePng(std::span<const uint8_t> bytes, uint32_t maxDimension, const RgbaDestination& destination);

// 8-bit RGB, or RGBA where keepAlpha, marked sRGB, at zlib's fastest level
// (a 1280x720 render encodes in two thirds of the time of level 3, for a file
// 8% larger). Throws ImageCodecError.
void encodePng(std::FILE* file, const Pixels& pixels, bool keepAlpha);

}  // namespace engine
