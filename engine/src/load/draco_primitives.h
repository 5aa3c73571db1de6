#pragma once
// KHR_draco_mesh_compression: each compressed primitive is decoded with
// Debian's libdraco, and its attribute and index accessors are replaced by
// accessors of the decoded data (in a DecodedBuffer), so that the rest of the
// loader never sees the extension.

#include <tiny_gltf.h>

#include "load/diagnostics.h"

namespace engine::gltf {

void decodeDracoPrimitives(tinygltf::Model& model, Diagnostics& diag);

}  // namespace engine::gltf
