#include "load/height_maps.h"

#include <map>
#include <tuple>

#include "reflect/load/height_to_normal.h"

namespace engine::gltf {

void convertHeightMaps(Scene& scene) {
    std::map<std::tuple<int, float>, int> converted;  // (height texture, strength) -> normal texture
    for (Material& material : scene.materials) {
        if (!material.heightTexture.present()) continue;
        const auto key = std::make_tuple(material.heightTexture.texture, material.heightStrength);
        auto it = converted.find(key);
        if (it == converted.end()) {
            const Texture height = scene.textures[material.heightTexture.texture];
            const bool repeats = height.sampler < 0 || (scene.samplers[height.sampler].wrapS == Wrap::Repeat &&
                                                        scene.samplers[height.sampler].wrapT == Wrap::Repeat);
            Image normals = heightToNormalMap(scene.images[height.image], material.heightStrength,
                                              repeats ? HeightBorder::Wrap : HeightBorder::Clamp);
            normals.name = scene.images[height.image].name + " (as normal map)";
            scene.images.push_back(std::move(normals));
            scene.textures.push_back({int(scene.images.size()) - 1, height.sampler});
            it = converted.emplace(key, int(scene.textures.size()) - 1).first;
        }
        material.normalTexture = material.heightTexture;
        material.normalTexture.texture = it->second;
        material.normalScale = 1.0f;
    }
}

}  // namespace engine::gltf
