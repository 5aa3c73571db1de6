#pragma once
// Reads a .gltf or .glb file into a tinygltf::Model, turning every parser
// complaint into a Diagnostics error or warning.
//
// Images are not decoded here: for images given by URI (external file or data
// URI) the encoded bytes are kept in tinygltf::Image::image with as_is set;
// images stored in a bufferView keep their bytes in the buffer and are read
// later through a bounds-checked view (tinygltf does not check that range).

#include <filesystem>

#include <tiny_gltf.h>

#include "load/diagnostics.h"

namespace engine::gltf {

// `confineFiles`: external files only from the file's folder and below.
tinygltf::Model parseDocument(const std::filesystem::path& path, bool confineFiles, Diagnostics& diag);

}  // namespace engine::gltf
