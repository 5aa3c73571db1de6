#include "load/extensions.h"

#include <algorithm>
#include <array>

namespace engine::gltf {

bool isSupportedExtension(std::string_view extension) {
    static constexpr std::array<std::string_view, 14> kSupported = {
        "KHR_texture_transform",      "KHR_materials_emissive_strength", "KHR_lights_punctual",
        "KHR_mesh_quantization",      "KHR_materials_unlit",             "KHR_materials_ior",
        "KHR_materials_specular",     "KHR_materials_variants",          "KHR_materials_transmission",
        "KHR_draco_mesh_compression", "EXT_meshopt_compression",         "EXT_texture_webp",
        "KHR_materials_clearcoat", "KHR_materials_volume"};
    return std::find(kSupported.begin(), kSupported.end(), extension) != kSupported.end();
}

}  // namespace engine::gltf
