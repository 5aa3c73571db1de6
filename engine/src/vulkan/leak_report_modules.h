#pragma once
// Under AddressSanitizer, the Vulkan loader unloads the driver and layers
// when the instance goes, before LeakSanitizer reports at exit: their leaks
// would then have no module name, and no suppression
// (tests/sanitizers/leaks.supp) could name them. In sanitized builds this
// keeps every shared object loaded now mapped until the process ends; in
// others it does nothing.

namespace engine {

void keepLoadedModulesForLeakReports();

}  // namespace engine
