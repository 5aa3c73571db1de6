#pragma once
// The engine's optional modules (libreflect_oiio, libreflect_draco), each a
// shared object with one C entry point, loaded with dlopen at first use from
// the folder REFLECT_IMAGE_MODULE_DIR names, else beside the program
// (../LIBDIR/reflect from its folder, as installed and as built), else where
// `cmake --install` or the Debian package put it. Never unloaded.

#include <string>

namespace engine {

struct ModuleEntry {
    void* entry = nullptr;  // the entry point's address, or null
    std::string why;        // when null: where it was looked for and what went wrong
};

// Loads the module `file` (e.g. "libreflect_oiio.so") privately
// (RTLD_LOCAL: its libraries' symbols stay its own) and looks up `entry`.
ModuleEntry loadModuleEntry(const char* file, const char* entry);

}  // namespace engine
