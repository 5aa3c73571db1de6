#include "common/data_files.h"

#include <cstdlib>
#include <system_error>

#include "reflect/base/error.h"

namespace cli {

namespace fs = std::filesystem;

fs::path dataDirectory() {
    if (const char* dir = std::getenv("REFLECT_DATA_DIR"); dir && *dir) return dir;
    std::error_code ec;
    const fs::path program = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw engine::Error("cannot find the program's own folder: " + ec.message() + " (set REFLECT_DATA_DIR)");
    return (program.parent_path() / REFLECT_DATA_FROM_BINDIR).lexically_normal();
}

fs::path defaultScenePath() {
    const fs::path scene = dataDirectory() / "scenes" / "default" / "default.gltf";
    std::error_code ec;
    if (!fs::is_regular_file(scene, ec))
        throw engine::Error("the default scene is not at " + scene.string() + " (name a scene file, or set REFLECT_DATA_DIR)");
    return scene;
}

}  // namespace cli
