#include "common/output_pattern.h"

#include <functional>

#include "common/cli_values.h"

namespace cli {
namespace {

// Calls `placeholder(name, width)` for each {...} in `pattern` and
// `literal(text)` between them; width is 0 without ":0N".
void walk(const std::string& option, const std::string& pattern, const std::function<void(const std::string&)>& literal,
          const std::function<void(const std::string&, int)>& placeholder) {
    size_t at = 0;
    while (at < pattern.size()) {
        const size_t open = pattern.find('{', at);
        if (open == std::string::npos) {
            literal(pattern.substr(at));
            return;
        }
        literal(pattern.substr(at, open - at));
        const size_t close = pattern.find('}', open);
        if (close == std::string::npos) throw UsageError(option + " " + pattern + ": a '{' without its '}'");
        const std::string inside = pattern.substr(open + 1, close - open - 1);
        const size_t colon = inside.find(':');
        const std::string name = inside.substr(0, colon);
        int width = 0;
        if (colon != std::string::npos) {
            const std::string format = inside.substr(colon + 1);
            if (name != "frame" || format.size() != 2 || format[0] != '0' || format[1] < '1' || format[1] > '9')
                throw UsageError(option + " " + pattern + ": {" + inside +
                                 "} is not a placeholder ({frame:04} pads the frame to 4 digits)");
            width = format[1] - '0';
        }
        if (name != "frame" && name != "scene" && name != "camera")
            throw UsageError(option + " " + pattern + ": {" + inside +
                             "} is not a placeholder ({frame}, {frame:04}, {scene}, {camera})");
        placeholder(name, width);
        at = close + 1;
    }
}

}  // namespace

void checkOutputPattern(const std::string& option, const std::string& pattern) {
    walk(
        option, pattern, [](const std::string&) {}, [](const std::string&, int) {});
}

bool namesPlaceholder(const std::string& pattern, const std::string& name) {
    bool found = false;
    walk(
        "", pattern, [](const std::string&) {},
        [&](const std::string& placeholder, int) { found = found || placeholder == name; });
    return found;
}

std::string expandOutputPattern(const std::string& pattern, const OutputNames& names) {
    std::string out;
    walk(
        "", pattern, [&](const std::string& text) { out += text; },
        [&](const std::string& name, int width) {
            if (name == "scene")
                out += names.scene;
            else if (name == "camera")
                out += names.camera;
            else {
                const std::string digits = std::to_string(names.frame);
                out += std::string(digits.size() < size_t(width) ? size_t(width) - digits.size() : 0, '0') + digits;
            }
        });
    return out;
}

}  // namespace cli
