#pragma once
// Decodes one encoded PNG or JPEG image from memory into 8-bit RGBA. Safe to
// call from several threads at once.

#include "load/image_header.h"
#include "reflect/scene/scene.h"

namespace engine::gltf {

// Fills width, height and rgba8 (not name). `header` comes from
// readImageHeader and was checked by the caller: the pixels take
// width * height * 4 bytes. Throws ImageDecodeError.
Image decodeImage(const EncodedImage& encoded, const ImageHeader& header);

}  // namespace engine::gltf
