// make_default_scene OUTDIR
//
// Writes the project's default scene to OUTDIR: default.gltf, default.bin and
// its PNG textures. The output depends on nothing but this program, so every
// run produces byte-identical files.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include "default_scene.h"
#include "document_builder.h"
#include "png_writer.h"
#include "verify.h"

namespace {

constexpr const char* kGenerator = "reflect make_default_scene";

void run(const std::filesystem::path& outDir) {
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) {
        throw std::runtime_error("cannot create " + outDir.string() + ": " + ec.message());
    }

    const scenegen::DefaultSceneImages images = scenegen::makeDefaultSceneImages();
    for (const scenegen::TextureImage* image : images.all()) {
        scenegen::writePng(*image, outDir / image->fileName);
    }

    scenegen::DocumentBuilder builder(kGenerator);
    scenegen::buildDefaultScene(builder, images);
    const std::filesystem::path gltfPath = outDir / "default.gltf";
    builder.write(gltfPath, "default.bin");
    scenegen::verifyWrittenScene(gltfPath, builder.contents());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2 || argv[1][0] == '\0') {
        std::fprintf(stderr, "usage: make_default_scene OUTDIR\n");
        return 2;
    }
    try {
        run(argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_default_scene: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
