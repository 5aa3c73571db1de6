#include "reflect/scene/packed_occlusion.h"

#include <map>
#include <utility>

namespace engine {
namespace {

bool readAlike(const TextureRef& a, const TextureRef& b) {
    return a.texCoord == b.texCoord && a.transform == b.transform;
}

bool decoded(const Image& image) {
    return image.width > 0 && image.height > 0 && image.rgba8.size() == size_t(image.width) * image.height * 4;
}

// The occlusion image's R with the rest of the metallic-roughness image.
Image packedImage(const Image& metallicRoughness, const Image& occlusion) {
    Image packed{metallicRoughness.name + " with the occlusion of " + occlusion.name, metallicRoughness.width,
                 metallicRoughness.height, metallicRoughness.rgba8};
    for (size_t i = 0; i < packed.rgba8.size(); i += 4) packed.rgba8[i] = occlusion.rgba8[i];
    return packed;
}

}  // namespace

void packOcclusion(Scene& scene) {
    // (metallic-roughness texture, occlusion texture) to the texture packing them.
    std::map<std::pair<int, int>, int> packedTextures;
    for (Material& m : scene.materials) {
        TextureRef& mr = m.metallicRoughnessTexture;
        TextureRef& ao = m.occlusionTexture;
        if (!mr.present() || !ao.present() || !readAlike(mr, ao)) continue;
        const Texture mrTexture = scene.textures[size_t(mr.texture)];
        const Texture aoTexture = scene.textures[size_t(ao.texture)];
        if (mrTexture.sampler != aoTexture.sampler || mrTexture.image < 0 || aoTexture.image < 0) continue;
        if (mrTexture.image == aoTexture.image) {
            ao.texture = mr.texture;
            m.occlusionInMetallicRoughness = true;
            continue;
        }
        const auto key = std::make_pair(mr.texture, ao.texture);
        auto found = packedTextures.find(key);
        if (found == packedTextures.end()) {
            const Image& mrImage = scene.images[size_t(mrTexture.image)];
            const Image& aoImage = scene.images[size_t(aoTexture.image)];
            if (!decoded(mrImage) || !decoded(aoImage) || mrImage.width != aoImage.width ||
                mrImage.height != aoImage.height)
                continue;
            scene.images.push_back(packedImage(mrImage, aoImage));
            scene.textures.push_back({int(scene.images.size() - 1), mrTexture.sampler});
            found = packedTextures.emplace(key, int(scene.textures.size() - 1)).first;
        }
        mr.texture = ao.texture = found->second;
        m.occlusionInMetallicRoughness = true;
    }
}

}  // namespace engine
