#pragma once
// libreflect_oiio (oiio_module/module_interface.h), loaded at its first use:
// from the folder REFLECT_IMAGE_MODULE_DIR names, else beside the program (../LIBDIR/reflect from its folder, as installed and as
// built), else where `cmake --install` or the Debian package put it.

#include "image/oiio_module/module_interface.h"

namespace engine {

// The module, or null where it cannot be loaded; `why` then says where it
// was looked for and what went wrong.
const ReflectImageModule* findImageModule(const char** why = nullptr);

}  // namespace engine
