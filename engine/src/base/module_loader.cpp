#include "base/module_loader.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include <dlfcn.h>

namespace engine {

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> moduleCandidates(const char* file) {
    std::vector<fs::path> candidates;
    // For a program of a user's against a tree installed elsewhere.
    if (const char* dir = std::getenv("REFLECT_IMAGE_MODULE_DIR"); dir && *dir)
        candidates.push_back(fs::path(dir) / file);
    std::error_code ec;
    const fs::path program = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((program.parent_path() / REFLECT_MODULE_FROM_BINDIR / file).lexically_normal());
    candidates.push_back(fs::path(REFLECT_MODULE_INSTALL_DIR) / file);
    if (fs::path(REFLECT_MODULE_PACKAGE_DIR) != fs::path(REFLECT_MODULE_INSTALL_DIR))
        candidates.push_back(fs::path(REFLECT_MODULE_PACKAGE_DIR) / file);
    return candidates;
}

}  // namespace

ModuleEntry loadModuleEntry(const char* file, const char* entry) {
    ModuleEntry loaded;
    loaded.why = "the module " + std::string(file) + " cannot be loaded:";
    for (const fs::path& candidate : moduleCandidates(file)) {
        void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* error = dlerror();
            loaded.why += " " + (error ? std::string(error) : candidate.string()) + ";";
            continue;
        }
        if ((loaded.entry = dlsym(handle, entry))) {
            loaded.why.clear();
            return loaded;
        }
        loaded.why += " " + candidate.string() + " has no " + entry + ";";
    }
    loaded.why.pop_back();
    return loaded;
}

}  // namespace engine
