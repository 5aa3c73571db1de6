#pragma once
// EXT_meshopt_compression: every bufferView with the extension is decoded
// with Debian's libmeshoptimizer (its mode, then its filter) into a
// DecodedBuffer and pointed there, so that accessors, images and animations
// read the decoded bytes as if the file had stored them plainly.

#include <tiny_gltf.h>

#include "load/diagnostics.h"

namespace engine::gltf {

void decodeMeshoptViews(tinygltf::Model& model, Diagnostics& diag);

// A buffer that only holds the uncompressed layout of meshopt views (the
// extension's "fallback"), which may come without data.
bool isMeshoptFallback(const tinygltf::Buffer& buffer);

}  // namespace engine::gltf
