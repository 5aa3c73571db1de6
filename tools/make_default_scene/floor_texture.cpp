#include "noise.h"
#include "procedural_textures.h"

#include <algorithm>
#include <cmath>

namespace scenegen {

TextureImage makeFloorBaseColor(int size) {
    return renderPattern("floor_tiles_basecolor.png", size, 3, ColorEncoding::Srgb, [](const glm::vec2& uv) {
        constexpr float kTilesPerSide = 2.0f;
        constexpr float kGroutHalfWidth = 0.012f;  // tile widths
        const glm::vec2 p = uv * kTilesPerSide;
        const glm::vec2 cell = glm::floor(p);
        const glm::vec2 f = p - cell;
        const float edge = std::min(std::min(f.x, 1.0f - f.x), std::min(f.y, 1.0f - f.y));
        if (edge < kGroutHalfWidth) {
            return glm::vec4(0.030f, 0.029f, 0.027f, 1.0f);
        }

        // Albedos stay low (about 0.06 and 0.15) so that the floor does not
        // outshine the objects standing on it.
        const bool light = (static_cast<int>(cell.x) + static_cast<int>(cell.y)) % 2 == 0;
        glm::vec3 tile = light ? glm::vec3(0.16f, 0.148f, 0.128f) : glm::vec3(0.055f, 0.058f, 0.066f);
        const float mottling = tiledFbm(uv, 8, 4, light ? 11u : 12u);
        tile *= 0.8f + 0.4f * mottling;
        // A slight darkening toward the rim reads as a bevelled tile edge.
        tile *= 0.85f + 0.15f * glm::smoothstep(kGroutHalfWidth, 0.07f, edge);
        return glm::vec4(tile, 1.0f);
    });
}

}  // namespace scenegen
