#include "image/image_module.h"

#include <string>

#include "base/module_loader.h"

namespace engine {

namespace {

struct LoadedModule {
    const ReflectImageModule* module = nullptr;
    std::string why;
};

LoadedModule loadModule() {
    const ModuleEntry loaded = loadModuleEntry("libreflect_oiio.so", REFLECT_IMAGE_MODULE_ENTRY);
    using Entry = const ReflectImageModule* (*)();
    if (!loaded.entry) return {nullptr, "the image " + loaded.why.substr(4)};
    return {reinterpret_cast<Entry>(loaded.entry)(), {}};
}

}  // namespace

const ReflectImageModule* findImageModule(const char** why) {
    static const LoadedModule loaded = loadModule();
    if (why) *why = loaded.why.c_str();
    return loaded.module;
}

}  // namespace engine
