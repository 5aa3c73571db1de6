// libFuzzer target of the glTF loader: each input is written as a .glb (when
// it starts with GLB's magic) or a .gltf file in a folder of its own and
// loaded with engine::loadScene, as the tools load scenes, with external
// files confined to that folder. Loading or engine::Error are the outcomes;
// any other exception, a crash, a sanitizer report, a timeout or running out
// of memory is a finding.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "reflect/base/error.h"
#include "reflect/load/scene_loader.h"

namespace {

namespace fs = std::filesystem;

// Made once per process, removed at exit.
const fs::path& inputFolder() {
    static const fs::path folder = [] {
        std::string pattern = (fs::temp_directory_path() / "reflect-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        std::atexit([] { fs::remove_all(inputFolder()); });
        return fs::path(pattern);
    }();
    return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const fs::path file = inputFolder() / (glb ? "input.glb" : "input.gltf");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    engine::LoadOptions options;
    options.confineFilesToFolder = true;
    try {
        engine::loadScene(file, options);
    } catch (const engine::Error&) {
        // A clear refusal: what hostile input should get.
    }
    return 0;
}
