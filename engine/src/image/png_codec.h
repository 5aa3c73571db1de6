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

// 8-bit RGB, or RGBA where keepAlpha, marked sRGB, in the fastest way
// measured (png_codec.cpp). Throws ImageCodecError.
void encodePng(std::FILE* file, const Pixels& pixels, bool keepAlpha);

}  // namespace engine
