#include "image/image_module.h"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <dlfcn.h>

namespace engine {

namespace {

namespace fs = std::filesystem;

constexpr const char* kModuleFile = "libreflect_oiio.so";

std::vector<fs::path> moduleCandidates() {
    std::vector<fs::path> candidates;
    // For a program of a user's against a tree installed elsewhere.
    if (const char* dir = std::getenv("REFLECT_IMAGE_MODULE_DIR"); dir && *dir)
        candidates.push_back(fs::path(dir) / kModuleFile);
    std::error_code ec;
    const fs::path program = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((program.parent_path() / REFLECT_MODULE_FROM_BINDIR / kModuleFile).lexically_normal());
    candidates.push_back(fs::path(REFLECT_MODULE_INSTALL_DIR) / kModuleFile);
    if (fs::path(REFLECT_MODULE_PACKAGE_DIR) != fs::path(REFLECT_MODULE_INSTALL_DIR))
        candidates.push_back(fs::path(REFLECT_MODULE_PACKAGE_DIR) / kModuleFile);
    return candidates;
}

struct LoadedModule {
    const ReflectImageModule* module = nullptr;
    std::string why;
};

LoadedModule loadModule() {
    LoadedModule loaded;
    loaded.why = "the image module " + std::string(kModuleFile) + " cannot be loaded:";
    for (const fs::path& candidate : moduleCandidates()) {
        // Never unloaded: OpenImageIO's libraries keep threads and state.
        void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* error = dlerror();
            loaded.why += " " + (error ? std::string(error) : candidate.string()) + ";";
            continue;
        }
        using Entry = const ReflectImageModule* (*)();
        if (auto entry = reinterpret_cast<Entry>(dlsym(handle, REFLECT_IMAGE_MODULE_ENTRY))) {
            loaded.module = entry();
            return loaded;
        }
        loaded.why += " " + candidate.string() + " has no " + REFLECT_IMAGE_MODULE_ENTRY + ";";
    }
    loaded.why.pop_back();
    return loaded;
}

}  // namespace

const ReflectImageModule* findImageModule(const char** why) {
    static const LoadedModule loaded = loadModule();
    if (why) *why = loaded.why.c_str();
    return loaded.module;
}

}  // namespace engine
