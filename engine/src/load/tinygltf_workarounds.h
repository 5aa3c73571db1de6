#pragma once
// Edits of a document's JSON text, before tinygltf 2.7 parses it, for what
// glTF allows and that parser refuses:
// - a primitive whose index accessor has no bufferView, as
//   KHR_draco_mesh_compression files have (the data comes from the
//   extension): every accessor without one is given bufferView 0 for the
//   parse, and gets back its missing bufferView after it (restoreMissingViews);
// - a buffer without a uri: tinygltf refuses it in a .gltf, and in a GLB
//   fills it with a copy of the BIN chunk, refusing a byteLength longer than
//   that chunk (EXT_meshopt_compression's fallback buffers are such). Such
//   buffers are given a byteLength of 1 for the parse; they hold no data;
// - a '+' in a file URI: tinygltf decodes it as a space (form encoding, not
//   a URI's), so "a+b.png" is not found. It is given as "%2B" for the parse,
//   and the model's URI gets its '+' back after it (restorePlusSigns);
// - a buffer whose data (its file or data URI) is longer than its
//   byteLength: glTF allows it (only shorter data is an error), tinygltf
//   wants the two equal. Such buffers are given their data's length for the
//   parse, and their data is cut back to byteLength after it
//   (restoreBufferLengths).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

namespace engine::gltf {

struct PatchedAccessors {
    std::string json;
    std::vector<int> accessors;  // those given a bufferView
};

// nullopt when no accessor lacks a bufferView (or the text is not readable:
// tinygltf then says why).
std::optional<PatchedAccessors> withViewForEveryAccessor(std::string_view json);
void restoreMissingViews(tinygltf::Model& model, const std::vector<int>& accessors);

// The buffers from index `first` on without a uri, given a byteLength of 1;
// nullopt when there are none.
std::optional<std::string> withUrilessBuffersShortened(std::string_view json, size_t first);

struct EscapedUris {
    std::string json;
    std::vector<int> images, buffers;  // those whose uri had a '+'
};
std::optional<EscapedUris> withPlusSignsEscaped(std::string_view json);
void restorePlusSigns(tinygltf::Model& model, const EscapedUris& escaped);

struct LengthenedBuffers {
    std::string json;
    std::vector<std::pair<int, uint64_t>> declared;  // each buffer given its data's length, and its byteLength
};
// `fileSize` is the length of the file a URI (as decoded from the JSON
// string, percent escapes and all) names; nullopt where it cannot be read.
// nullopt when no buffer's data is longer than it says.
std::optional<LengthenedBuffers> withBuffersAsLongAsTheirData(
    std::string_view json, const std::function<std::optional<uint64_t>(const std::string& uri)>& fileSize);
void restoreBufferLengths(tinygltf::Model& model, const LengthenedBuffers& lengthened);

}  // namespace engine::gltf
