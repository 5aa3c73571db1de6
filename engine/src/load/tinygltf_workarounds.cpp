#include "load/tinygltf_workarounds.h"

#include <algorithm>
#include <utility>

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

std::optional<EscapedUris> withPlusSignsEscaped(std::string_view json) {
    EscapedUris out;
    std::vector<JsonEdit> edits;
    for (auto [name, indices] : {std::pair{"images", &out.images}, std::pair{"buffers", &out.buffers}}) {
        const std::optional<std::vector<JsonObjectSpan>> objects = topLevelArrayObjects(json, name);
        if (!objects) continue;
        for (size_t i = 0; i < objects->size(); ++i) {
            const JsonMember* uri = (*objects)[i].find("uri");
            if (!uri) continue;
            const std::string_view value = json.substr(uri->valueBegin, uri->valueEnd - uri->valueBegin);
            if (value.rfind("\"data:", 0) == 0 || value.find('+') == std::string_view::npos) continue;
            for (size_t at = value.find('+'); at != std::string_view::npos; at = value.find('+', at + 1))
                edits.push_back({uri->valueBegin + at, 1, "%2B"});
            indices->push_back(static_cast<int>(i));
        }
    }
    if (edits.empty()) return std::nullopt;
    std::sort(edits.begin(), edits.end(), [](const JsonEdit& a, const JsonEdit& b) { return a.at < b.at; });
    out.json = applyEdits(json, edits);
    return out;
}

void restorePlusSigns(tinygltf::Model& model, const EscapedUris& escaped) {
    const auto restore = [](std::string& uri) {
        for (size_t at = uri.find("%2B"); at != std::string::npos; at = uri.find("%2B", at + 1))
            uri.replace(at, 3, "+");
    };
    for (int i : escaped.images)
        if (static_cast<size_t>(i) < model.images.size()) restore(model.images[static_cast<size_t>(i)].uri);
    for (int i : escaped.buffers)
        if (static_cast<size_t>(i) < model.buffers.size()) restore(model.buffers[static_cast<size_t>(i)].uri);
}

}  // namespace engine::gltf
