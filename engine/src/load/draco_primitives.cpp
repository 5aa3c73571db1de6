#include "load/draco_primitives.h"

#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/module_loader.h"
#include "load/accessor_reader.h"
#include "load/decoded_buffer.h"
#include "load/draco_module/module_interface.h"
#include "load/gltf_values.h"

namespace engine::gltf {

namespace {

constexpr const char* kExtension = "KHR_draco_mesh_compression";

// What all of a file's Draco primitives may decode to together: far more
// than real scenes, far less than a hostile file could ask for.
constexpr size_t kMaxDecodedBytes = size_t{1} << 30;

// The module, loaded at the first Draco primitive; failing that, the file
// cannot be read, and the message says why.
const ReflectDracoModule& dracoModule(const Diagnostics& diag, const std::string& where) {
    static const ModuleEntry loaded = loadModuleEntry("libreflect_draco.so", REFLECT_DRACO_MODULE_ENTRY);
    if (!loaded.entry) diag.fail(where + ": " + loaded.why);
    using Entry = const ReflectDracoModule* (*)();
    return *reinterpret_cast<Entry>(loaded.entry)();
}

struct MeshRelease {
    const ReflectDracoModule* module;
    void operator()(ReflectDracoMesh* mesh) const { module->release(mesh); }
};
using DracoMesh = std::unique_ptr<ReflectDracoMesh, MeshRelease>;

class DracoDecoder {
public:
    DracoDecoder(tinygltf::Model& model, Diagnostics& diag) : model_(model), diag_(diag), decoded_(model) {}

    void decode(tinygltf::Primitive& primitive, const std::string& what) {
        const tinygltf::Value* extension = findExtension(primitive.extensions, kExtension, diag_, what);
        if (!extension) return;
        const std::string where = what + " " + kExtension;
        if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP)
            diag_.fail(where + ": the primitive's mode must be TRIANGLES or TRIANGLE_STRIP");
        const std::optional<int> view = intMember(*extension, "bufferView", diag_, where);
        if (!view) diag_.fail(where + " has no bufferView");
        const tinygltf::Value& attributes = extension->Get("attributes");
        if (!attributes.IsObject()) diag_.fail(where + " has no attributes object");

        const ReflectDracoMesh& mesh = meshOf(*view, where);
        const size_t points = module_->pointCount(&mesh);
        for (const std::string& name : attributes.Keys()) {
            const std::optional<int> id = intMember(attributes, name, diag_, where + " attributes");
            if (!id || *id < 0) diag_.fail(where + " attribute " + quoted(name) + " has no valid id");
            const auto accessor = primitive.attributes.find(name);
            if (accessor == primitive.attributes.end())
                diag_.fail(where + " has attribute " + quoted(name) + ", which the primitive's attributes lack");
            accessor->second =
                decodedAttribute(accessor->second, mesh, static_cast<uint32_t>(*id), points, where + " " + name);
        }
        if (primitive.indices >= 0) primitive.indices = decodedIndices(primitive.indices, mesh, where);
        // Draco decodes strips to a list of triangles.
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
    }

private:
    const ReflectDracoMesh& meshOf(int view, const std::string& where) {
        if (auto found = meshes_.find(view); found != meshes_.end()) return *found->second;
        if (!module_) module_ = &dracoModule(diag_, where);
        const ByteRange bytes = bufferViewBytes(model_, view, diag_, where);
        char error[256] = {};
        DracoMesh mesh(module_->decode(bytes.data, bytes.size, error, sizeof(error)), MeshRelease{module_});
        if (!mesh) diag_.fail(where + ": cannot decode the Draco data: " + oneLine(error));
        return *meshes_.emplace(view, std::move(mesh)).first->second;
    }

    int newAccessor(int original, int view, size_t count) {
        tinygltf::Accessor accessor = model_.accessors[static_cast<size_t>(original)];
        accessor.bufferView = view;
        accessor.byteOffset = 0;
        accessor.count = count;
        accessor.sparse = tinygltf::Accessor().sparse;
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size() - 1);
    }

    void reserve(size_t bytes, const std::string& where) {
        if (bytes > kMaxDecodedBytes - decodedBytes_)
            diag_.fail(where + ": the Draco data decodes to more than " + std::to_string(kMaxDecodedBytes >> 20) +
                       " MiB in all");
        decodedBytes_ += bytes;
    }

    const tinygltf::Accessor& checkedAccessor(int index, size_t count, const std::string& where) {
        const size_t i = requireIndex(index, model_.accessors.size(), diag_, where, "accessor");
        const tinygltf::Accessor& accessor = model_.accessors[i];
        if (accessor.count != count)
            diag_.fail(where + ": accessor " + std::to_string(index) + " has count " + std::to_string(accessor.count) +
                       ", the decoded data " + std::to_string(count));
        return accessor;
    }

    int decodedAttribute(int original, const ReflectDracoMesh& mesh, uint32_t id, size_t points,
                         const std::string& where) {
        const tinygltf::Accessor& accessor = checkedAccessor(original, points, where);
        const int components = componentCount(accessor.type);
        const size_t bytes = static_cast<size_t>(componentSize(accessor.componentType));
        if (components == 0 || bytes == 0)
            diag_.fail(where + ": accessor " + std::to_string(original) + " is not a vector of a glTF component type");
        // Vertex attribute elements start at multiples of 4 bytes in glTF.
        const size_t stride = (bytes * static_cast<size_t>(components) + 3) / 4 * 4;
        reserve(stride * points, where);
        const int componentType = accessor.componentType;
        const int view = decoded_.addView(stride * points, static_cast<int>(stride));
        switch (module_->attribute(&mesh, id, componentType, components, decoded_.bytes(view).data(), stride)) {
            case 0: break;
            case 1: diag_.fail(where + ": the compressed data has no attribute " + std::to_string(id));
            default: diag_.fail(where + ": the decoded attribute cannot be converted to its accessor's type");
        }
        return newAccessor(original, view, points);
    }

    int decodedIndices(int original, const ReflectDracoMesh& mesh, const std::string& where) {
        const size_t count = size_t{module_->faceCount(&mesh)} * 3;
        const tinygltf::Accessor& accessor = checkedAccessor(original, count, where + " indices");
        const size_t size = static_cast<size_t>(componentSize(accessor.componentType));
        if (accessor.type != TINYGLTF_TYPE_SCALAR || accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
            size == 0)
            diag_.fail(where + ": index accessor " + std::to_string(original) + " is not of unsigned integers");
        reserve(size * count + 4 * count, where);
        std::vector<uint32_t> indices(count);
        module_->indices(&mesh, indices.data());
        const uint64_t limit = size == 4 ? uint64_t{UINT32_MAX} : (uint64_t{1} << (8 * size)) - 1;
        const int view = decoded_.addView(size * count, 0);
        uint8_t* out = decoded_.bytes(view).data();
        for (uint32_t index : indices) {
            if (index > limit) diag_.fail(where + ": a decoded index does not fit its accessor's type");
            std::memcpy(out, &index, size);  // little-endian: the low bytes
            out += size;
        }
        return newAccessor(original, view, count);
    }

    tinygltf::Model& model_;
    Diagnostics& diag_;
    DecodedBuffer decoded_;
    const ReflectDracoModule* module_ = nullptr;
    std::map<int, DracoMesh> meshes_;
    size_t decodedBytes_ = 0;
};

}  // namespace

void decodeDracoPrimitives(tinygltf::Model& model, Diagnostics& diag) {
    DracoDecoder decoder(model, diag);
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        tinygltf::Mesh& mesh = model.meshes[m];
        for (size_t p = 0; p < mesh.primitives.size(); ++p)
            decoder.decode(mesh.primitives[p], describe("mesh", m, mesh.name) + " primitive " + std::to_string(p));
    }
}

}  // namespace engine::gltf
