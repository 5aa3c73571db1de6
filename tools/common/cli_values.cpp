#include "common/cli_values.h"

#include <charconv>
#include <cmath>

namespace cli {

void forEachArgument(int argc, const char* const* argv,
                     const std::function<bool(const std::string& arg, const std::function<std::string()>& value)>& take) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc || argv[i + 1][0] == '\0') throw UsageError(arg + " needs a value");
            return argv[++i];
        };
        if (!take(arg, value)) throw UsageError("unknown option " + arg + " (see --help)");
    }
}

float parseFloat(const std::string& option, const std::string& text) {
    float value = 0.0f;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        throw UsageError(option + " expects a number, not '" + text + "'");
    return value;
}

long parseInt(const std::string& option, const std::string& text, long min, long max) {
    long value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
        throw UsageError(option + " expects a whole number, not '" + text + "'");
    if (value < min || value > max)
        throw UsageError(option + " must be between " + std::to_string(min) + " and " + std::to_string(max));
    return value;
}

glm::vec3 parseVec3(const std::string& option, const std::string& text) {
    glm::vec3 v;
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        size_t comma = text.find(',', start);
        if ((i < 2) != (comma != std::string::npos)) throw UsageError(option + " expects x,y,z, not '" + text + "'");
        v[i] = parseFloat(option, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma + 1;
    }
    return v;
}

}  // namespace cli
