#pragma once
// Checked conversions of the numbers tinygltf hands over (doubles, raw
// arrays, extension objects as tinygltf::Value) into the engine's types.
// Every function fails through Diagnostics, naming `what`.

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "load/diagnostics.h"

namespace engine::gltf {

// A finite double that fits a float.
float toFloat(double value, const Diagnostics& diag, const std::string& what);

// An array of exactly N finite numbers; `fallback` when the array is empty
// (tinygltf's "absent").
glm::vec3 toVec3(const std::vector<double>& values, glm::vec3 fallback, const Diagnostics& diag,
                 const std::string& what);
glm::vec4 toVec4(const std::vector<double>& values, glm::vec4 fallback, const Diagnostics& diag,
                 const std::string& what);

// The extension object `name` in `extensions`, or nullptr when absent; an
// extension that is present but not a JSON object is an error.
const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                     const Diagnostics& diag, const std::string& what);

// Members of a JSON object: nullopt when absent, an error when of the wrong type.
std::optional<double> numberMember(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                                   const std::string& what);
std::optional<int> intMember(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                             const std::string& what);
std::optional<glm::vec2> vec2Member(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                                    const std::string& what);
std::optional<glm::vec3> vec3Member(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                                    const std::string& what);

// An index into a glTF array of `count` `targetKind`s that must be in range.
size_t requireIndex(int index, size_t count, const Diagnostics& diag, const std::string& what,
                    const std::string& targetKind);

// An optional index: -1 (absent) stays -1, anything else must be in range.
int checkIndex(int index, size_t count, const Diagnostics& diag, const std::string& what,
               const std::string& targetKind);

}  // namespace engine::gltf
