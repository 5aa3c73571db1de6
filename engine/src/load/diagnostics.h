#pragma once
// Messages of the loader: every error and warning names the file first and is
// one line, whatever the file's own strings contain.

#include <string>
#include <string_view>
#include <vector>

namespace engine::gltf {

// A name or URI from the file, fit for a one-line message: quoted, control
// characters replaced, long strings (data URIs) cut short.
std::string quoted(std::string_view text);

// Joins the lines of a multi-line message (tinygltf's) with
// "; " and drops surrounding blanks.
std::string oneLine(std::string_view text);

// A message fit for a terminal: one line, no control characters, base64
// payloads of data URIs cut short, at most a few hundred characters.
std::string clip(std::string_view message);

// A number as a person would write it: 0.5, 1e+30.
std::string formatNumber(double value);

// How a glTF object is called in messages: "mesh 2 ('body')" or "mesh 2".
std::string describe(std::string_view kind, size_t index, std::string_view name);

class Diagnostics {
public:
    explicit Diagnostics(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }

    [[noreturn]] void fail(const std::string& what) const;
    void warn(const std::string& what);

    std::vector<std::string> takeWarnings() { return std::move(warnings_); }

private:
    std::string file_;
    std::vector<std::string> warnings_;
};

}  // namespace engine::gltf
