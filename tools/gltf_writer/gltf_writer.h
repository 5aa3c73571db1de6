#pragma once
// glTF documents assembled from JSON fragments, with their binary buffer and
// GLB container. The default scene's generator writes its scene with it, and
// the tests write theirs, well-formed or deliberately not: a fragment is any
// text, so a test can give a member a wrong type or leave one out.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gltf {

// Component types, spelled out so that code reads like the specification.
constexpr int kByte = 5120;
constexpr int kUnsignedByte = 5121;
constexpr int kShort = 5122;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;

// `bytes` as a data URI (base64).
std::string dataUri(const std::vector<uint8_t>& bytes, const std::string& mime = "application/octet-stream");

// `items`, each JSON text, as a JSON array.
std::string array(const std::vector<std::string>& items);

// `value` as a JSON number that reads back as exactly the same double, always
// with a fraction or an exponent ("1.0", not "1") so that a reader keeps it a
// floating-point number.
std::string number(double value);

// Little-endian binary data, each append aligned to its element size and to
// at least 4 bytes (as float accessors require).
class BufferBuilder {
public:
    template <typename T>
    size_t append(const std::vector<T>& values) {
        return appendBytes(values.data(), values.size() * sizeof(T), sizeof(T));
    }
    size_t appendBytes(const void* data, size_t size, size_t alignment);
    const std::vector<uint8_t>& bytes() const { return bytes_; }

private:
    std::vector<uint8_t> bytes_;
};

// A glTF document: each array holds its items as JSON text and is written
// only when not empty. Buffer 0 holds `bin`.
struct GltfBuilder {
    BufferBuilder bin;
    std::string asset = R"({"version":"2.0"})";
    std::string bufferName;  // buffer 0's name, written when not empty
    std::vector<std::string> moreBuffers;  // buffers 1, 2, ... as JSON text, after buffer 0
    std::vector<std::string> bufferViews, accessors, meshes, materials, textures, images, samplers, nodes, scenes,
        cameras, animations, skins;
    std::string extraMembers;  // more top-level members, e.g. R"("scene": 0)", without a trailing comma

    // A bufferView of buffer 0 with more members in `extra`; returns its index.
    int addView(size_t byteOffset, size_t byteLength, size_t byteStride = 0, const std::string& extra = "");
    // Appends `values` to the buffer with a bufferView and an accessor of
    // `type` ("SCALAR", "VEC3", ...) and `componentType`; returns the accessor.
    template <typename T>
    int addAccessor(const std::vector<T>& values, const std::string& type, int componentType, bool normalized = false,
                    const std::string& extra = "") {
        const size_t offset = bin.append(values);
        const int view = addView(offset, values.size() * sizeof(T));
        return addAccessorJson(view, componentType, values.size() / components(type), type, normalized, extra);
    }
    // An accessor of bufferView `view` (none when negative) with more members
    // in `extra`; returns its index.
    int addAccessorJson(int view, int componentType, size_t count, const std::string& type, bool normalized = false,
                        const std::string& extra = "");
    int addPositions(const std::vector<float>& xyz) { return addAccessor(xyz, "VEC3", kFloat); }
    // A mesh of one primitive with `attributes` (JSON object body) and more
    // primitive members in `extra`; returns the mesh index.
    int addMesh(const std::string& attributes, const std::string& extra = "");

    static size_t components(const std::string& type);

    // The document with buffer 0 as a data URI, or with `bufferUri` as given
    // (e.g. an external file name), or for GLB with no URI at all.
    std::string json() const;
    std::string json(const std::string& bufferUri) const;
    std::string glbJson() const;

private:
    std::string document(const std::string* bufferUri) const;
};

// A GLB with the JSON chunk and, when `bin` is not empty, a BIN chunk.
std::vector<uint8_t> encodeGlb(const std::string& json, const std::vector<uint8_t>& bin);

}  // namespace gltf
