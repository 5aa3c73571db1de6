#pragma once
// JPEG through libjpeg-turbo: baseline and progressive, grey, YCbCr, RGB and
// CMYK in, 8-bit RGBA out.

#include <cstdio>
#include <span>

#include "image/codec.h"
#include "reflect/image/image_io.h"

namespace engine {

// Images wider or taller than maxDimension are refused from the header, and
// a file whose data ends before its last row is an error rather than rows
// of grey. Throws ImageCodecError, or what `destination` throws.
void decodeJpeg(std::span<const uint8_t> bytes, uint32_t maxDimension, const RgbaDestination& destination);

// Quality 95 without chroma subsampling (a render's thin coloured edges
// survive); alpha is dropped. Throws ImageCodecError.
void encodeJpeg(std::FILE* file, const Pixels& pixels);

}  // namespace engine
