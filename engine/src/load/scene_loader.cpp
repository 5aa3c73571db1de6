#include "reflect/load/scene_loader.h"

#include <algorithm>
#include <array>
#include <exception>
#include <string_view>

#include "base/heap.h"
#include "load/animation_channels.h"
#include "load/cameras_lights.h"
#include "load/diagnostics.h"
#include "load/draco_primitives.h"
#include "load/extensions.h"
#include "load/gltf_document.h"
#include "load/height_maps.h"
#include "load/image_batch.h"
#include "load/materials.h"
#include "load/meshes.h"
#include "load/meshopt_views.h"
#include "load/nodes.h"
#include "load/skins.h"
#include "load/textures.h"
#include "load/variants.h"
#include "reflect/base/error.h"
#include "reflect/scene/animate.h"

namespace engine {

namespace {

void checkExtensions(const tinygltf::Model& model, gltf::Diagnostics& diag) {
    for (const std::string& extension : model.extensionsRequired)
        if (!gltf::isSupportedExtension(extension)) diag.fail("requires unsupported extension " + gltf::quoted(extension));
    for (const std::string& extension : model.extensionsUsed)
        if (!gltf::isSupportedExtension(extension)) diag.warn("uses extension " + gltf::quoted(extension) + ", which is ignored");
}

Scene load(const std::filesystem::path& path, const LoadOptions& options, gltf::Diagnostics& diag) {
    tinygltf::Model model = gltf::parseDocument(path, options.confineFilesToFolder, diag);
    checkExtensions(model, diag);
    // Decoded first, so that everything after reads plain bufferViews and
    // accessors; meshopt first, since a Draco bufferView may itself be one.
    gltf::decodeMeshoptViews(model, diag);
    gltf::decodeDracoPrimitives(model, diag);

    Scene scene;
    // The images decode on worker threads while the rest is built here.
    gltf::ImageBatch images(gltf::buildTextures(model, diag, scene), options.maxImageDimension, diag);
    gltf::buildMaterials(model, diag, scene);
    gltf::buildVariants(model, diag, scene);
    gltf::buildMeshes(model, diag, scene);
    gltf::buildCameras(model, diag, scene);
    gltf::buildLights(model, diag, scene);
    gltf::buildSkins(model, diag, scene);
    gltf::buildNodes(model, options, diag, scene);
    gltf::buildAnimations(model, diag, scene);
    updatePose(scene);
    scene.images = images.wait(diag);
    gltf::convertHeightMaps(scene);
    scene.warnings = diag.takeWarnings();
    // The decoders' buffers and the parsed document's go back to the system.
    returnFreedMemory();
    return scene;
}

}  // namespace

Scene loadScene(const std::filesystem::path& path, const LoadOptions& options) {
    gltf::Diagnostics diag(path.string());
    try {
        return load(path, options, diag);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        // Out of memory and the like: still one engine::Error naming the file.
        diag.fail(std::string("cannot be loaded: ") + e.what());
    }
}

}  // namespace engine
