#include "load/accessor_reader.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace engine::gltf {

namespace {

// An accessor without a bufferView is all zeros, so its count costs nothing in
// the file; cap what such an accessor may make us allocate.
constexpr uint64_t kMaxElementsWithoutData = uint64_t{1} << 20;

const char* componentTypeName(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return "unsupported";
    }
}

const char* typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

// offset + stride * (count - 1) + elementSize <= length, without overflow.
bool elementsFit(uint64_t offset, uint64_t stride, uint64_t count, uint64_t elementSize, uint64_t length) {
    if (count == 0) return offset <= length;
    uint64_t span = 0;
    uint64_t end = 0;
    if (__builtin_mul_overflow(stride, count - 1, &span)) return false;
    if (__builtin_add_overflow(offset, span, &end)) return false;
    if (__builtin_add_overflow(end, elementSize, &end)) return false;
    return end <= length;
}

template <typename Out, typename Src>
Out convertComponent(Src value, bool normalized) {
    if constexpr (std::is_same_v<Out, float>) {
        if (!normalized || std::is_same_v<Src, float>) return static_cast<float>(value);
        // glTF 2.0, "Animations"/"Meshes": normalized integer to float.
        if constexpr (std::is_same_v<Src, int8_t>) return std::max(static_cast<float>(value) / 127.0f, -1.0f);
        if constexpr (std::is_same_v<Src, uint8_t>) return static_cast<float>(value) / 255.0f;
        if constexpr (std::is_same_v<Src, int16_t>) return std::max(static_cast<float>(value) / 32767.0f, -1.0f);
        if constexpr (std::is_same_v<Src, uint16_t>) return static_cast<float>(value) / 65535.0f;
        return static_cast<float>(value);
    } else {
        return static_cast<Out>(value);
    }
}

struct Source {
    const uint8_t* base = nullptr;
    uint64_t stride = 0;
    size_t count = 0;
    int componentType = 0;
    int components = 0;
    bool normalized = false;
};

template <typename Out, typename Src>
void convertTyped(const Source& src, Out* out) {
    const auto comps = static_cast<size_t>(src.components);
    if (std::is_same_v<Out, Src> && src.stride == sizeof(Src) * comps) {
        std::memcpy(out, src.base, src.count * comps * sizeof(Src));
        return;
    }
    for (size_t i = 0; i < src.count; ++i) {
        const uint8_t* element = src.base + i * src.stride;
        for (size_t c = 0; c < comps; ++c) {
            Src value;
            std::memcpy(&value, element + c * sizeof(Src), sizeof(Src));
            out[i * comps + c] = convertComponent<Out>(value, src.normalized);
        }
    }
}

template <typename Out>
void convert(const Source& src, Out* out) {
    switch (src.componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: convertTyped<Out, int8_t>(src, out); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: convertTyped<Out, uint8_t>(src, out); break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: convertTyped<Out, int16_t>(src, out); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: convertTyped<Out, uint16_t>(src, out); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: convertTyped<Out, uint32_t>(src, out); break;
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            if constexpr (std::is_same_v<Out, float>) convertTyped<Out, float>(src, out);
            break;
        default: break;  // rejected while validating
    }
}

class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, int index, const Diagnostics& diag, const std::string& role)
        : model_(model), diag_(diag) {
        if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
            diag.fail(role + ": accessor " + std::to_string(index) + " is out of range (the file has " +
                      std::to_string(model.accessors.size()) + ")");
        accessor_ = &model.accessors[static_cast<size_t>(index)];
        what_ = "accessor " + std::to_string(index) + " (" + role + ")";
    }

    void requireType(std::initializer_list<int> allowed) const {
        if (std::find(allowed.begin(), allowed.end(), accessor_->type) != allowed.end()) return;
        std::string expected;
        for (int type : allowed) expected += std::string(expected.empty() ? "" : " or ") + typeName(type);
        fail(std::string("has type ") + typeName(accessor_->type) + ", expected " + expected);
    }

    void requireComponentTypes(std::initializer_list<int> allowed) const {
        if (std::find(allowed.begin(), allowed.end(), accessor_->componentType) != allowed.end()) return;
        fail("has componentType " + std::to_string(accessor_->componentType) + " (" +
             componentTypeName(accessor_->componentType) + "), which is not allowed here");
    }

    template <typename Out>
    std::vector<Out> read() const {
        const int components = componentCount(accessor_->type);
        const uint64_t size = componentSize(accessor_->componentType);
        if (components == 0 || size == 0) fail("has an unsupported type or componentType");
        if (accessor_->normalized && (accessor_->componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                                      accessor_->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            fail(std::string("is normalized, which componentType ") + componentTypeName(accessor_->componentType) +
                 " does not allow");

        const uint64_t count = accessor_->count;
        const uint64_t elementSize = size * static_cast<uint64_t>(components);
        Source src{nullptr, 0, static_cast<size_t>(count), accessor_->componentType, components, accessor_->normalized};
        if (accessor_->bufferView != -1) {
            const ByteRange view = viewBytes(accessor_->bufferView);
            const uint64_t declaredStride = model_.bufferViews[static_cast<size_t>(accessor_->bufferView)].byteStride;
            src.stride = declaredStride != 0 ? declaredStride : elementSize;
            if (!elementsFit(accessor_->byteOffset, src.stride, count, elementSize, view.size))
                fail("reads past the end of bufferView " + std::to_string(accessor_->bufferView) + " (byteOffset " +
                     std::to_string(accessor_->byteOffset) + ", stride " + std::to_string(src.stride) + ", count " +
                     std::to_string(count) + ", bufferView length " + std::to_string(view.size) + ")");
            src.base = view.data + accessor_->byteOffset;
        } else if (count > kMaxElementsWithoutData) {
            fail("has no bufferView and " + std::to_string(count) + " elements (at most " +
                 std::to_string(kMaxElementsWithoutData) + " allowed)");
        }

        std::vector<Out> out(static_cast<size_t>(count) * static_cast<size_t>(components), Out{0});
        if (src.base != nullptr && count > 0) convert(src, out.data());
        if (accessor_->sparse.isSparse) applySparse(out, components, elementSize);
        return out;
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { diag_.fail(what_ + " " + problem); }

    ByteRange viewBytes(int view) const { return bufferViewBytes(model_, view, diag_, what_); }

    // Sparse indices and values are tightly packed (glTF forbids byteStride
    // on their bufferViews).
    template <typename Out>
    void applySparse(std::vector<Out>& out, int components, uint64_t elementSize) const {
        const auto& sparse = accessor_->sparse;
        const uint64_t count = accessor_->count;
        if (sparse.count < 1 || static_cast<uint64_t>(sparse.count) > count)
            fail("has sparse count " + std::to_string(sparse.count) + ", expected 1 to " + std::to_string(count));
        if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) fail("has a negative sparse byteOffset");
        const auto sparseCount = static_cast<size_t>(sparse.count);

        const int indexType = sparse.indices.componentType;
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail("has sparse indices of componentType " + std::to_string(indexType) + ", expected an unsigned type");
        const uint64_t indexSize = componentSize(indexType);
        const ByteRange indexView = viewBytes(sparse.indices.bufferView);
        const auto indexOffset = static_cast<uint64_t>(sparse.indices.byteOffset);
        if (!elementsFit(indexOffset, indexSize, sparseCount, indexSize, indexView.size))
            fail("has sparse indices that read past the end of bufferView " +
                 std::to_string(sparse.indices.bufferView));
        std::vector<uint32_t> indices(sparseCount);
        convert(Source{indexView.data + indexOffset, indexSize, sparseCount, indexType, 1, false}, indices.data());

        const ByteRange valueView = viewBytes(sparse.values.bufferView);
        const auto valueOffset = static_cast<uint64_t>(sparse.values.byteOffset);
        if (!elementsFit(valueOffset, elementSize, sparseCount, elementSize, valueView.size))
            fail("has sparse values that read past the end of bufferView " + std::to_string(sparse.values.bufferView));
        const auto comps = static_cast<size_t>(components);
        std::vector<Out> values(sparseCount * comps);
        convert(Source{valueView.data + valueOffset, elementSize, sparseCount, accessor_->componentType, components,
                       accessor_->normalized},
                values.data());

        for (size_t k = 0; k < sparseCount; ++k) {
            if (indices[k] >= count)
                fail("has sparse index " + std::to_string(indices[k]) + " out of range (count " +
                     std::to_string(count) + ")");
            std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(k * comps), comps,
                        out.begin() + static_cast<std::ptrdiff_t>(indices[k] * comps));
        }
    }

    const tinygltf::Model& model_;
    const Diagnostics& diag_;
    const tinygltf::Accessor* accessor_ = nullptr;
    std::string what_;
};

}  // namespace

uint64_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not glTF 2.0
    }
}

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        // Only float matrices are read (inverse bind matrices), whose
        // columns need no padding.
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

ByteRange bufferViewBytes(const tinygltf::Model& model, int index, const Diagnostics& diag, const std::string& what) {
    if (index < 0 || static_cast<size_t>(index) >= model.bufferViews.size())
        diag.fail(what + ": bufferView " + std::to_string(index) + " is out of range (the file has " +
                  std::to_string(model.bufferViews.size()) + ")");
    const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(index)];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
        diag.fail("bufferView " + std::to_string(index) + ": buffer " + std::to_string(view.buffer) +
                  " is out of range (the file has " + std::to_string(model.buffers.size()) + ")");
    const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(view.buffer)].data;
    if (!elementsFit(view.byteOffset, 0, 1, view.byteLength, data.size()))
        diag.fail("bufferView " + std::to_string(index) + " (byteOffset " + std::to_string(view.byteOffset) +
                  ", byteLength " + std::to_string(view.byteLength) + ") extends past the end of buffer " +
                  std::to_string(view.buffer) + " (" + std::to_string(data.size()) + " bytes)");
    return {data.data() + view.byteOffset, view.byteLength};
}

FloatElements readFloats(const tinygltf::Model& model, int index, std::initializer_list<int> allowedTypes,
                         const Diagnostics& diag, const std::string& role) {
    AccessorReader reader(model, index, diag, role);
    reader.requireType(allowedTypes);
    reader.requireComponentTypes({TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                  TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_COMPONENT_TYPE_FLOAT});
    const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
    return {accessor.count, componentCount(accessor.type), reader.read<float>()};
}

std::vector<glm::mat4> readMatrices(const tinygltf::Model& model, int index, const Diagnostics& diag,
                                    const std::string& role) {
    AccessorReader reader(model, index, diag, role);
    reader.requireType({TINYGLTF_TYPE_MAT4});
    reader.requireComponentTypes({TINYGLTF_COMPONENT_TYPE_FLOAT});
    const std::vector<float> values = reader.read<float>();
    std::vector<glm::mat4> matrices(values.size() / 16);
    for (size_t m = 0; m < matrices.size(); ++m)  // both column-major
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row) matrices[m][column][row] = values[m * 16 + size_t(column * 4 + row)];
    return matrices;
}

std::vector<uint32_t> readJoints(const tinygltf::Model& model, int index, const Diagnostics& diag,
                                 const std::string& role) {
    AccessorReader reader(model, index, diag, role);
    reader.requireType({TINYGLTF_TYPE_VEC4});
    reader.requireComponentTypes({TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
    return reader.read<uint32_t>();
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int index, const Diagnostics& diag,
                                  const std::string& role) {
    AccessorReader reader(model, index, diag, role);
    reader.requireType({TINYGLTF_TYPE_SCALAR});
    reader.requireComponentTypes({TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
    return reader.read<uint32_t>();
}

}  // namespace engine::gltf
