#pragma once
// The one way the loader reads glTF binary data: every accessor, sparse part
// and bufferView is checked against its bufferView and buffer (64-bit,
// overflow-safe) before a byte is touched, honours byteStride, and converts
// every component type, normalized or not, as the glTF spec defines.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "load/diagnostics.h"

namespace engine::gltf {

// Bytes per component of a glTF component type (0 for one glTF 2.0 lacks),
// and components per element of an accessor type (SCALAR to VEC4, MAT4; 0
// for others).
uint64_t componentSize(int componentType);
int componentCount(int type);

struct ByteRange {
    const uint8_t* data = nullptr;
    size_t size = 0;
};

// Bytes of bufferView `index`, checked to lie within its buffer.
ByteRange bufferViewBytes(const tinygltf::Model& model, int index, const Diagnostics& diag, const std::string& what);

// Accessor elements as floats, `components` per element, tightly packed.
struct FloatElements {
    size_t count = 0;
    int components = 0;
    std::vector<float> values;

    const float* operator[](size_t i) const { return values.data() + i * static_cast<size_t>(components); }
};

// Reads accessor `index`, whose type must be one of `allowedTypes`
// (TINYGLTF_TYPE_SCALAR, _VEC2, _VEC3, _VEC4). `role` says what the accessor
// is used for, e.g. "POSITION of mesh 0 ('x') primitive 0".
FloatElements readFloats(const tinygltf::Model& model, int index, std::initializer_list<int> allowedTypes,
                         const Diagnostics& diag, const std::string& role);

// Reads a MAT4 accessor of floats (inverse bind matrices).
std::vector<glm::mat4> readMatrices(const tinygltf::Model& model, int index, const Diagnostics& diag,
                                    const std::string& role);

// Reads a VEC4 accessor of unsigned bytes or shorts (JOINTS_n), four values
// per element.
std::vector<uint32_t> readJoints(const tinygltf::Model& model, int index, const Diagnostics& diag,
                                 const std::string& role);

// Reads a SCALAR accessor of unsigned bytes, shorts or ints (vertex indices).
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int index, const Diagnostics& diag,
                                  const std::string& role);

}  // namespace engine::gltf
