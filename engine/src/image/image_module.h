#pragma once
// libreflect_oiio (oiio_module/module_interface.h), loaded at its first use
// as base/module_loader.h says.

#include "image/oiio_module/module_interface.h"

namespace engine {

// The module, or null where it cannot be loaded; `why` then says where it
// was looked for and what went wrong.
const ReflectImageModule* findImageModule(const char** why = nullptr);

}  // namespace engine
