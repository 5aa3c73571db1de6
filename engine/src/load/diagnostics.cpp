#include "load/diagnostics.h"

#include <cctype>
#include <sstream>

#include "reflect/base/error.h"

namespace engine::gltf {

namespace {

constexpr size_t kMaxQuotedLength = 64;
constexpr size_t kMaxMessageLength = 480;
constexpr size_t kKeptBase64 = 8;

bool isBase64(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/' || c == '='; }

}  // namespace

std::string quoted(std::string_view text) {
    std::string out = "'";
    const bool cut = text.size() > kMaxQuotedLength;
    for (char c : text.substr(0, kMaxQuotedLength)) {
        const auto u = static_cast<unsigned char>(c);
        out += (u < 0x20 || u == 0x7f) ? '?' : c;
    }
    if (cut) out += "...";
    out += "'";
    return out;
}

std::string oneLine(std::string_view text) {
    std::string out;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t' || line.front() == '\r'))
            line.remove_prefix(1);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
            line.remove_suffix(1);
        if (!line.empty()) {
            if (!out.empty()) out += "; ";
            out += line;
        }
        start = end + 1;
    }
    return out;
}

std::string clip(std::string_view message) {
    const std::string line = oneLine(message);
    std::string out;
    size_t i = 0;
    for (; i < line.size() && out.size() < kMaxMessageLength; ++i) {
        const auto u = static_cast<unsigned char>(line[i]);
        out += (u < 0x20 || u == 0x7f) ? '?' : line[i];
        if (out.size() >= 7 && out.compare(out.size() - 7, 7, "base64,") == 0) {
            size_t end = i + 1;
            while (end < line.size() && isBase64(line[end])) ++end;
            if (end - (i + 1) > kKeptBase64) {
                out.append(line, i + 1, kKeptBase64);
                out += "...";
                i = end - 1;
            }
        }
    }
    if (i < line.size()) out += "...";
    return out;
}

std::string formatNumber(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string describe(std::string_view kind, size_t index, std::string_view name) {
    std::string out = std::string(kind) + " " + std::to_string(index);
    if (!name.empty()) out += " (" + quoted(name) + ")";
    return out;
}

void Diagnostics::fail(const std::string& what) const { throw Error(file_ + ": " + clip(what)); }

void Diagnostics::warn(const std::string& what) { warnings_.push_back(file_ + ": " + clip(what)); }

}  // namespace engine::gltf
