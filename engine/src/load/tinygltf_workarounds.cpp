#include "load/tinygltf_workarounds.h"

#include <algorithm>
#include <charconv>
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

namespace {

// A URI from a JSON string without escapes (nullopt for one with), percent
// escapes decoded; '+' is itself.
std::optional<std::string> decodedUri(std::string_view quotedValue) {
    if (quotedValue.size() < 2 || quotedValue.front() != '"' || quotedValue.back() != '"') return std::nullopt;
    const std::string_view text = quotedValue.substr(1, quotedValue.size() - 2);
    if (text.find('\\') != std::string_view::npos) return std::nullopt;
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        unsigned value = 0;
        if (text[i] == '%' && i + 2 < text.size() &&
            std::from_chars(text.data() + i + 1, text.data() + i + 3, value, 16).ptr == text.data() + i + 3) {
            out += char(value);
            i += 2;
        } else {
            out += text[i];
        }
    }
    return out;
}

// The bytes a base64 data URI holds.
uint64_t base64Bytes(std::string_view uri) {
    const size_t marker = uri.find(";base64,");
    uint64_t symbols = 0;
    for (size_t i = marker + 8; i < uri.size() && uri[i] != '='; ++i) symbols += uri[i] != '\\';
    return symbols * 3 / 4;
}

}  // namespace

std::optional<LengthenedBuffers> withBuffersAsLongAsTheirData(
    std::string_view json, const std::function<std::optional<uint64_t>(const std::string& uri)>& fileSize) {
    const std::optional<std::vector<JsonObjectSpan>> buffers = topLevelArrayObjects(json, "buffers");
    if (!buffers) return std::nullopt;
    LengthenedBuffers out;
    std::vector<JsonEdit> edits;
    for (size_t i = 0; i < buffers->size(); ++i) {
        const JsonMember* uri = (*buffers)[i].find("uri");
        const JsonMember* length = (*buffers)[i].find("byteLength");
        if (!uri || !length) continue;
        const std::string_view lengthText = json.substr(length->valueBegin, length->valueEnd - length->valueBegin);
        uint64_t declared = 0;
        if (std::from_chars(lengthText.data(), lengthText.data() + lengthText.size(), declared).ptr !=
            lengthText.data() + lengthText.size())
            continue;
        const std::string_view value = json.substr(uri->valueBegin, uri->valueEnd - uri->valueBegin);
        std::optional<uint64_t> actual;
        if (value.rfind("\"data:", 0) == 0) {
            if (value.find(";base64,") != std::string_view::npos)
                actual = base64Bytes(value.substr(1, value.size() - 2));
        } else if (const std::optional<std::string> name = decodedUri(value)) {
            actual = fileSize(*name);
        }
        if (!actual || *actual <= declared) continue;
        edits.push_back({length->valueBegin, lengthText.size(), std::to_string(*actual)});
        out.declared.emplace_back(static_cast<int>(i), declared);
    }
    if (edits.empty()) return std::nullopt;
    out.json = applyEdits(json, edits);
    return out;
}

void restoreBufferLengths(tinygltf::Model& model, const LengthenedBuffers& lengthened) {
    for (const auto& [index, declared] : lengthened.declared) {
        if (static_cast<size_t>(index) >= model.buffers.size()) continue;
        std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(index)].data;
        if (data.size() > declared) data.resize(static_cast<size_t>(declared));
    }
}

}  // namespace engine::gltf
