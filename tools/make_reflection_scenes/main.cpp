// make_reflection_scenes OUTDIR
//
// Writes the scenes the reflection error table measures (reflection_scenes.h)
// to OUTDIR, each as NAME.gltf and NAME.bin. The output depends on nothing
// but this program, so every run produces byte-identical files.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "document_builder.h"
#include "reflection_scenes.h"
#include "verify.h"

int main(int argc, char** argv) {
    if (argc != 2 || argv[1][0] == '\0') {
        std::fprintf(stderr, "usage: make_reflection_scenes OUTDIR\n");
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
        for (const scenegen::ReflectionScene& scene : scenegen::reflectionScenes()) {
            scenegen::DocumentBuilder builder("reflect make_reflection_scenes");
            scene.build(builder);
            const std::filesystem::path gltf = dir / (scene.name + ".gltf");
            builder.write(gltf, scene.name + ".bin");
            scenegen::verifyWrittenScene(gltf, builder.contents());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_reflection_scenes: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
