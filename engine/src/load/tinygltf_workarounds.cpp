#include "load/tinygltf_workarounds.h"

#include "load/json_text.h"

namespace engine::gltf {

std::optional<PatchedAccessors> withViewForEveryAccessor(std::string_view json) {
    const std::optional<std::vector<JsonObjectSpan>> accessors = topLevelArrayObjects(json, "accessors");
    if (!accessors) return std::nullopt;
    PatchedAccessors out;
    std::vector<JsonEdit> edits;
    for (size_t i = 0; i < accessors->size(); ++i) {
        const JsonObjectSpan& accessor = (*accessors)[i];
        if (accessor.find("bufferView")) continue;
        edits.push_back({accessor.begin + 1, 0, accessor.members.empty() ? "\"bufferView\":0" : "\"bufferView\":0,"});
        out.accessors.push_back(static_cast<int>(i));
    }
    if (edits.empty()) return std::nullopt;
    out.json = applyEdits(json, edits);
    return out;
}

void restoreMissingViews(tinygltf::Model& model, const std::vector<int>& accessors) {
    for (int index : accessors)
        if (index >= 0 && static_cast<size_t>(index) < model.accessors.size())
            model.accessors[static_cast<size_t>(index)].bufferView = -1;
}

std::optional<std::string> withUrilessBuffersShortened(std::string_view json, size_t first) {
    const std::optional<std::vector<JsonObjectSpan>> buffers = topLevelArrayObjects(json, "buffers");
    if (!buffers) return std::nullopt;
    std::vector<JsonEdit> edits;
    for (size_t i = first; i < buffers->size(); ++i) {
        const JsonObjectSpan& buffer = (*buffers)[i];
        const JsonMember* length = buffer.find("byteLength");
        if (buffer.find("uri") || !length) continue;
        edits.push_back({length->valueBegin, length->valueEnd - length->valueBegin, "1"});
    }
    if (edits.empty()) return std::nullopt;
    return applyEdits(json, edits);
}

}  // namespace engine::gltf
