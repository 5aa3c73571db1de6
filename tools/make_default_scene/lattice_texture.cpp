#include "noise.h"
#include "procedural_textures.h"

#include <algorithm>
#include <cmath>

namespace scenegen {

TextureImage makeLatticeBaseColor(int size) {
    return renderPattern("lattice_basecolor.png", size, 4, ColorEncoding::Srgb, [](const glm::vec2& uv) {
        constexpr float kCells = 3.0f;
        constexpr float kBarHalfWidth = 0.045f;  // cell widths
        constexpr float kFrameWidth = 0.05f;     // uv units

        // Circles of radius 1/2 centred on the cell centres and on the cell
        // corners overlap into the classic interlocking-ring lattice.
        const glm::vec2 p = uv * kCells;
        const glm::vec2 toCenter = glm::fract(p) - 0.5f;
        const glm::vec2 toCorner = glm::fract(p + 0.5f) - 0.5f;
        const float ring = std::min(std::abs(glm::length(toCenter) - 0.5f), std::abs(glm::length(toCorner) - 0.5f));
        const float edge = std::min(std::min(uv.x, 1.0f - uv.x), std::min(uv.y, 1.0f - uv.y));
        const bool solid = ring < kBarHalfWidth || edge < kFrameWidth;

        // Dark red lacquer. Cut-out texels keep the lacquer colour so that
        // filtering does not bleed a dark fringe into the bars' edges.
        const float grain = tiledFbm(glm::vec2(uv.x * 0.5f, uv.y * 2.0f), 16, 4, 41u);
        const glm::vec3 lacquer = glm::vec3(0.25f, 0.045f, 0.03f) * (0.85f + 0.3f * grain);
        return glm::vec4(lacquer, solid ? 1.0f : 0.0f);
    });
}

}  // namespace scenegen
