#include "load/json_text.h"

namespace engine::gltf {

namespace {

class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    // The position after the value starting at `at` (skipping blanks first).
    std::optional<size_t> skipValue(size_t at) const {
        at = skipBlanks(at);
        if (at >= text_.size()) return std::nullopt;
        if (text_[at] == '"') return stringEnd(at);
        if (text_[at] != '{' && text_[at] != '[') {
            const size_t end = text_.find_first_of(",}] \t\r\n", at);
            return end == std::string_view::npos ? text_.size() : end;
        }
        int depth = 0;
        for (size_t i = at; i < text_.size(); ++i) {
            const char c = text_[i];
            if (c == '"') {
                const std::optional<size_t> end = stringEnd(i);
                if (!end) return std::nullopt;
                i = *end - 1;
            } else if (c == '{' || c == '[') {
                ++depth;
            } else if ((c == '}' || c == ']') && --depth == 0) {
                return i + 1;
            }
        }
        return std::nullopt;
    }

    // The members of the object whose '{' is at `at`; `end` gets the position after its '}'.
    std::optional<std::vector<JsonMember>> members(size_t at, size_t& end) const {
        std::vector<JsonMember> out;
        size_t i = skipBlanks(at + 1);
        if (i < text_.size() && text_[i] == '}') {
            end = i + 1;
            return out;
        }
        while (i < text_.size() && text_[i] == '"') {
            const std::optional<size_t> keyEnd = stringEnd(i);
            if (!keyEnd) return std::nullopt;
            JsonMember member;
            member.key = text_.substr(i + 1, *keyEnd - i - 2);
            i = skipBlanks(*keyEnd);
            if (i >= text_.size() || text_[i] != ':') return std::nullopt;
            member.valueBegin = skipBlanks(i + 1);
            const std::optional<size_t> valueEnd = skipValue(member.valueBegin);
            if (!valueEnd) return std::nullopt;
            member.valueEnd = *valueEnd;
            out.push_back(member);
            i = skipBlanks(*valueEnd);
            if (i < text_.size() && text_[i] == '}') {
                end = i + 1;
                return out;
            }
            if (i >= text_.size() || text_[i] != ',') return std::nullopt;
            i = skipBlanks(i + 1);
        }
        return std::nullopt;
    }

    size_t skipBlanks(size_t at) const {
        const size_t next = text_.find_first_not_of(" \t\r\n", at);
        return next == std::string_view::npos ? text_.size() : next;
    }

    char at(size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

private:
    // The position after the string whose opening quote is at `open`.
    std::optional<size_t> stringEnd(size_t open) const {
        for (size_t i = open + 1; i < text_.size(); ++i) {
            if (text_[i] == '\\')
                ++i;
            else if (text_[i] == '"')
                return i + 1;
        }
        return std::nullopt;
    }

    std::string_view text_;
};

}  // namespace

const JsonMember* JsonObjectSpan::find(std::string_view key) const {
    for (const JsonMember& member : members)
        if (member.key == key) return &member;
    return nullptr;
}

std::optional<std::vector<JsonObjectSpan>> topLevelArrayObjects(std::string_view json, std::string_view name) {
    const Scanner scanner(json);
    // A UTF-8 byte order mark, which JSON parsers skip.
    const size_t root = scanner.skipBlanks(json.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0);
    if (scanner.at(root) != '{') return std::nullopt;
    size_t rootEnd = 0;
    const std::optional<std::vector<JsonMember>> top = scanner.members(root, rootEnd);
    if (!top) return std::nullopt;
    for (const JsonMember& member : *top) {
        if (member.key != name) continue;
        if (scanner.at(member.valueBegin) != '[') return std::nullopt;
        std::vector<JsonObjectSpan> objects;
        size_t i = scanner.skipBlanks(member.valueBegin + 1);
        while (scanner.at(i) == '{') {
            JsonObjectSpan object;
            object.begin = i;
            size_t end = 0;
            std::optional<std::vector<JsonMember>> members = scanner.members(i, end);
            if (!members) return std::nullopt;
            object.members = std::move(*members);
            objects.push_back(std::move(object));
            i = scanner.skipBlanks(end);
            if (scanner.at(i) == ',') i = scanner.skipBlanks(i + 1);
        }
        if (scanner.at(i) != ']') return std::nullopt;
        return objects;
    }
    return std::nullopt;
}

std::string applyEdits(std::string_view json, const std::vector<JsonEdit>& edits) {
    std::string out;
    out.reserve(json.size() + edits.size() * 16);
    size_t copied = 0;
    for (const JsonEdit& edit : edits) {
        out.append(json.substr(copied, edit.at - copied));
        out.append(edit.insert);
        copied = edit.at + edit.erase;
    }
    out.append(json.substr(copied));
    return out;
}

}  // namespace engine::gltf
