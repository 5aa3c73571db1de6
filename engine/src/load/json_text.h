#pragma once
// Just enough of JSON to edit a glTF document's text before tinygltf parses
// it: the objects of one top-level array with their members' positions, and
// edits applied by position. Strings (with escapes) and nesting are honoured;
// anything malformed is left for tinygltf to report.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace engine::gltf {

struct JsonMember {
    std::string_view key;
    size_t valueBegin = 0;  // the value's first character
    size_t valueEnd = 0;    // one past its last
};

struct JsonObjectSpan {
    size_t begin = 0;  // its '{'
    std::vector<JsonMember> members;

    const JsonMember* find(std::string_view key) const;
};

// The elements of the top-level array `name`, in order; nullopt when the text
// is not an object with such an array of objects.
std::optional<std::vector<JsonObjectSpan>> topLevelArrayObjects(std::string_view json, std::string_view name);

struct JsonEdit {
    size_t at = 0;     // where the replaced text begins
    size_t erase = 0;  // how many characters it has
    std::string insert;
};

// `json` with `edits` (sorted by position, not overlapping) applied.
std::string applyEdits(std::string_view json, const std::vector<JsonEdit>& edits);

}  // namespace engine::gltf
