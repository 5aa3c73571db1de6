#pragma once
// Reading option values from a command line. Every failure is a UsageError
// whose message names the option and the text it could not use.

#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

namespace cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Walks argv: `take(arg, value)` handles each argument, calling value() to
// read the option's value (a UsageError when there is none), and returns
// false for an option it does not know, which is then a UsageError.
void forEachArgument(int argc, const char* const* argv,
                     const std::function<bool(const std::string& arg, const std::function<std::string()>& value)>& take);

float parseFloat(const std::string& option, const std::string& text);
long parseInt(const std::string& option, const std::string& text, long min, long max);
glm::vec3 parseVec3(const std::string& option, const std::string& text);  // "x,y,z"

template <typename Enum>
Enum parseChoice(const std::string& option, const std::string& text, const std::map<std::string, Enum>& choices) {
    auto it = choices.find(text);
    if (it != choices.end()) return it->second;
    std::string names;
    for (const auto& [name, value] : choices) names += (names.empty() ? "" : ", ") + name;
    throw UsageError(option + " expects one of " + names + ", not '" + text + "'");
}

}  // namespace cli
