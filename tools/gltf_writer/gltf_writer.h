#pragma once
// What writing glTF files takes, for every test suite that writes glTF.

#include <cstdint>
#include <string>
#include <vector>

namespace gltf {

// `bytes` as a data URI (base64).
std::string dataUri(const std::vector<uint8_t>& bytes, const std::string& mime = "application/octet-stream");

}  // namespace gltf
