#include "verify.h"

#include <stdexcept>
#include <string>

#include <tiny_gltf.h>

namespace scenegen {
namespace {

// tinygltf reports one problem per line; the tool reports on one line.
std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
        text.pop_back();
    }
    for (size_t pos = text.find('\n'); pos != std::string::npos; pos = text.find('\n', pos)) {
        text.replace(pos, 1, "; ");
    }
    return text;
}

void expectCount(const char* what, size_t actual, size_t expected) {
    if (actual != expected) {
        throw std::runtime_error(std::string("read back ") + std::to_string(actual) + " " + what + ", wrote " +
                                 std::to_string(expected));
    }
}

}  // namespace

void verifyWrittenScene(const std::filesystem::path& gltfPath, const ExpectedContents& expected) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error;
    std::string warning;
    const std::string file = gltfPath.string();
    const bool ok = loader.LoadASCIIFromFile(&model, &error, &warning, file);
    if (!ok || !error.empty()) {
        throw std::runtime_error("reading back " + file + " failed: " + oneLine(error));
    }
    if (!warning.empty()) {
        throw std::runtime_error("reading back " + file + " warned: " + oneLine(warning));
    }
    expectCount("nodes", model.nodes.size(), expected.nodes);
    expectCount("meshes", model.meshes.size(), expected.meshes);
    expectCount("materials", model.materials.size(), expected.materials);
    expectCount("images", model.images.size(), expected.images);
    expectCount("lights", model.lights.size(), expected.lights);
    expectCount("cameras", model.cameras.size(), expected.cameras);
    for (const tinygltf::Image& image : model.images) {
        if (image.width <= 0 || image.height <= 0 || image.image.empty()) {
            throw std::runtime_error("reading back " + file + ": image '" + image.uri + "' did not decode");
        }
    }
}

}  // namespace scenegen
