#include "load/meshopt_views.h"

#include <meshoptimizer.h>

#include <cstring>
#include <string>

#include "load/accessor_reader.h"
#include "load/decoded_buffer.h"
#include "load/gltf_values.h"

namespace engine::gltf {

namespace {

constexpr const char* kExtension = "EXT_meshopt_compression";

// The codecs' best case: an attribute byte of 16 elements in 2 header bits,
// hence 64 decoded bytes for one encoded byte; a triangle in one byte (12
// bytes of 32-bit indices). A view that claims more than 64 times its
// compressed bytes (plus the fixed tail) is refused before anything is
// allocated.
constexpr uint64_t kMaxRatio = 64;
constexpr uint64_t kTailAllowance = 4096;

// What all of a file's meshopt views may decode to together.
constexpr uint64_t kMaxDecodedBytes = uint64_t{1} << 30;

std::string stringMember(const tinygltf::Value& object, const std::string& key, const std::string& fallback,
                         const Diagnostics& diag, const std::string& what) {
    if (!object.Has(key)) return fallback;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsString()) diag.fail(what + ": " + key + " is not a string");
    return value.Get<std::string>();
}

uint64_t requiredCount(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                       const std::string& what) {
    const std::optional<double> value = numberMember(object, key, diag, what);
    if (!value) diag.fail(what + " has no " + key);
    if (!(*value >= 0) || *value > 9.0e15 || *value != static_cast<double>(static_cast<uint64_t>(*value)))
        diag.fail(what + ": " + key + " is not a non-negative integer");
    return static_cast<uint64_t>(*value);
}

class MeshoptDecoder {
public:
    MeshoptDecoder(tinygltf::Model& model, Diagnostics& diag) : model_(model), diag_(diag), decoded_(model) {}

    void decode(size_t viewIndex) {
        const std::string what =
            describe("bufferView", viewIndex, model_.bufferViews[viewIndex].name) + " " + kExtension;
        const tinygltf::Value* extension =
            findExtension(model_.bufferViews[viewIndex].extensions, kExtension, diag_, what);
        if (!extension) return;
        const std::optional<int> buffer = intMember(*extension, "buffer", diag_, what);
        if (!buffer) diag_.fail(what + " has no buffer");
        const size_t source = requireIndex(*buffer, model_.buffers.size(), diag_, what, "buffer");
        if (isMeshoptFallback(model_.buffers[source]))
            diag_.fail(what + " reads its compressed data from fallback buffer " + std::to_string(source));
        const uint64_t offset = extension->Has("byteOffset") ? requiredCount(*extension, "byteOffset", diag_, what) : 0;
        const uint64_t length = requiredCount(*extension, "byteLength", diag_, what);
        const uint64_t stride = requiredCount(*extension, "byteStride", diag_, what);
        const uint64_t count = requiredCount(*extension, "count", diag_, what);
        const std::string mode = stringMember(*extension, "mode", "", diag_, what);
        const std::string filter = stringMember(*extension, "filter", "NONE", diag_, what);
        checkLayout(viewIndex, stride, count, mode, filter, what);

        const std::vector<unsigned char>& data = model_.buffers[source].data;
        if (offset > data.size() || length > data.size() - offset)
            diag_.fail(what + ": bytes " + std::to_string(offset) + "+" + std::to_string(length) +
                       " extend past the end of buffer " + std::to_string(source) + " (" + std::to_string(data.size()) +
                       " bytes)");
        const uint64_t size = stride * count;
        if (size > kMaxRatio * length + kTailAllowance)
            diag_.fail(what + " claims " + std::to_string(size) + " decoded bytes from " + std::to_string(length) +
                       ", more than the codec can encode in them");
        if (size > kMaxDecodedBytes - decodedBytes_)
            diag_.fail(what + ": the meshopt data decodes to more than " + std::to_string(kMaxDecodedBytes >> 20) +
                       " MiB in all");
        decodedBytes_ += size;

        const size_t parentStride = model_.bufferViews[viewIndex].byteStride;
        const int view = decoded_.addView(static_cast<size_t>(size), static_cast<int>(parentStride));
        // addView may have moved the source buffer's data: take it again.
        const uint8_t* encoded = model_.buffers[source].data.data() + offset;
        uint8_t* out = decoded_.bytes(view).data();
        int status = 0;
        if (mode == "ATTRIBUTES")
            status = meshopt_decodeVertexBuffer(out, count, stride, encoded, length);
        else if (mode == "TRIANGLES")
            status = meshopt_decodeIndexBuffer(out, count, stride, encoded, length);
        else
            status = meshopt_decodeIndexSequence(out, count, stride, encoded, length);
        if (status != 0)
            diag_.fail(what + ": cannot decode the " + mode + " data (error " + std::to_string(status) + ")");
        if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out, count, stride);
        if (filter == "QUATERNION") meshopt_decodeFilterQuat(out, count, stride);
        if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(out, count, stride);

        // The view now reads the decoded bytes, with its own layout.
        tinygltf::BufferView& parent = model_.bufferViews[viewIndex];
        const tinygltf::BufferView& decodedView = model_.bufferViews[static_cast<size_t>(view)];
        parent.buffer = decodedView.buffer;
        parent.byteOffset = decodedView.byteOffset;
    }

private:
    // The extension's "must hold" list.
    void checkLayout(size_t viewIndex, uint64_t stride, uint64_t count, const std::string& mode,
                     const std::string& filter, const std::string& what) const {
        const tinygltf::BufferView& parent = model_.bufferViews[viewIndex];
        if (mode != "ATTRIBUTES" && mode != "TRIANGLES" && mode != "INDICES")
            diag_.fail(what + " has mode " + quoted(mode) + ", not ATTRIBUTES, TRIANGLES or INDICES");
        if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL")
            diag_.fail(what + " has filter " + quoted(filter) + ", not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
        if (parent.byteStride != 0 && parent.byteStride != stride)
            diag_.fail(what + ": byteStride " + std::to_string(stride) + " differs from the bufferView's " +
                       std::to_string(parent.byteStride));
        if (stride == 0 || count > UINT64_MAX / stride || parent.byteLength != stride * count)
            diag_.fail(what + ": the bufferView's byteLength " + std::to_string(parent.byteLength) +
                       " is not byteStride times count");
        const bool indices = mode != "ATTRIBUTES";
        if (!indices && (stride % 4 != 0 || stride > 256))
            diag_.fail(what +
                       ": ATTRIBUTES need a byteStride that is a multiple of "
                       "4, at most 256");
        if (mode == "TRIANGLES" && count % 3 != 0) diag_.fail(what + ": TRIANGLES need a count divisible by 3");
        if (indices && stride != 2 && stride != 4) diag_.fail(what + ": " + mode + " need a byteStride of 2 or 4");
        if (indices && filter != "NONE") diag_.fail(what + ": " + mode + " take no filter");
        if (filter == "OCTAHEDRAL" && stride != 4 && stride != 8)
            diag_.fail(what + ": OCTAHEDRAL needs a byteStride of 4 or 8");
        if (filter == "QUATERNION" && stride != 8) diag_.fail(what + ": QUATERNION needs a byteStride of 8");
    }

    tinygltf::Model& model_;
    Diagnostics& diag_;
    DecodedBuffer decoded_;
    uint64_t decodedBytes_ = 0;
};

}  // namespace

bool isMeshoptFallback(const tinygltf::Buffer& buffer) {
    const auto extension = buffer.extensions.find(kExtension);
    if (extension == buffer.extensions.end() || !extension->second.IsObject()) return false;
    const tinygltf::Value& fallback = extension->second.Get("fallback");
    return fallback.IsBool() && fallback.Get<bool>();
}

void decodeMeshoptViews(tinygltf::Model& model, Diagnostics& diag) {
    MeshoptDecoder decoder(model, diag);
    const size_t views = model.bufferViews.size();  // the decoded ones are added after them
    for (size_t v = 0; v < views; ++v) decoder.decode(v);
}

}  // namespace engine::gltf
