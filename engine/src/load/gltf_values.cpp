#include "load/gltf_values.h"

#include <cmath>
#include <limits>

namespace engine::gltf {

namespace {

template <int N>
glm::vec<N, float> toVec(const std::vector<double>& values, glm::vec<N, float> fallback, const Diagnostics& diag,
                         const std::string& what) {
    if (values.empty()) return fallback;
    if (values.size() != N)
        diag.fail(what + " has " + std::to_string(values.size()) + " numbers, expected " + std::to_string(N));
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) out[i] = toFloat(values[static_cast<size_t>(i)], diag, what);
    return out;
}

template <int N>
std::optional<glm::vec<N, float>> vecMember(const tinygltf::Value& object, const std::string& key,
                                            const Diagnostics& diag, const std::string& what) {
    if (!object.Has(key)) return std::nullopt;
    const std::string problem = what + ": '" + key + "' is not an array of " + std::to_string(N) + " numbers";
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsArray() || value.ArrayLen() != N) diag.fail(problem);
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) {
        const tinygltf::Value& element = value.Get(i);
        if (!element.IsNumber()) diag.fail(problem);
        out[i] = toFloat(element.GetNumberAsDouble(), diag, what + " '" + key + "'");
    }
    return out;
}

}  // namespace

float toFloat(double value, const Diagnostics& diag, const std::string& what) {
    if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max())
        diag.fail(what + " is not a finite number");
    return static_cast<float>(value);
}

glm::vec3 toVec3(const std::vector<double>& values, glm::vec3 fallback, const Diagnostics& diag,
                 const std::string& what) {
    return toVec<3>(values, fallback, diag, what);
}

glm::vec4 toVec4(const std::vector<double>& values, glm::vec4 fallback, const Diagnostics& diag,
                 const std::string& what) {
    return toVec<4>(values, fallback, diag, what);
}

const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                     const Diagnostics& diag, const std::string& what) {
    const auto it = extensions.find(name);
    if (it == extensions.end()) return nullptr;
    if (!it->second.IsObject()) diag.fail(what + ": " + name + " is not a JSON object");
    return &it->second;
}

std::optional<double> numberMember(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                                   const std::string& what) {
    if (!object.Has(key)) return std::nullopt;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsNumber()) diag.fail(what + ": '" + key + "' is not a number");
    return value.GetNumberAsDouble();
}

std::optional<int> intMember(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                             const std::string& what) {
    if (!object.Has(key)) return std::nullopt;
    const tinygltf::Value& value = object.Get(key);
    if (value.IsInt()) return value.Get<int>();
    // JSON writers may print an integer as 1.0.
    if (value.IsReal()) {
        const double d = value.Get<double>();
        if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) <= std::numeric_limits<int>::max())
            return static_cast<int>(d);
    }
    diag.fail(what + ": '" + key + "' is not an integer");
}

std::optional<glm::vec2> vec2Member(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                                    const std::string& what) {
    return vecMember<2>(object, key, diag, what);
}

std::optional<glm::vec3> vec3Member(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                                    const std::string& what) {
    return vecMember<3>(object, key, diag, what);
}

size_t requireIndex(int index, size_t count, const Diagnostics& diag, const std::string& what,
                    const std::string& targetKind) {
    if (index < 0 || static_cast<size_t>(index) >= count)
        diag.fail(what + ": " + targetKind + " " + std::to_string(index) + " is out of range (the file has " +
                  std::to_string(count) + ")");
    return static_cast<size_t>(index);
}

int checkIndex(int index, size_t count, const Diagnostics& diag, const std::string& what,
               const std::string& targetKind) {
    if (index == -1) return -1;
    return static_cast<int>(requireIndex(index, count, diag, what, targetKind));
}

}  // namespace engine::gltf
