#include <algorithm>
#include <cmath>

#include "noise.h"
#include "procedural_textures.h"

namespace scenegen {

namespace {

// 0 at distance 1 and beyond, 1 at the centre, with a rounded profile.
float dome(float distance) { return distance < 1.0f ? std::sqrt(1.0f - distance * distance) : 0.0f; }

// A bevelled ridge of half-width w around distance 0.
float ridge(float distance, float w) { return std::max(0.0f, 1.0f - std::abs(distance) / w); }

}  // namespace

TextureImage makeReliefHeight(int size) {
    return renderPattern("relief_height.png", size, 3, ColorEncoding::Linear, [](const glm::vec2& uv) {
        // The plaque is three times as wide as it is tall: work in units of
        // its height so that the domes come out round.
        const glm::vec2 p(uv.x * kReliefAspect, uv.y);
        const float edge = std::min(std::min(p.x, kReliefAspect - p.x), std::min(p.y, 1.0f - p.y));
        float height = 0.55f * ridge(edge - 0.07f, 0.04f);  // a raised frame just inside the border

        // Five bosses along the middle, with rings of studs around each.
        for (int i = 0; i < 5; ++i) {
            const glm::vec2 centre((float(i) + 0.5f) * kReliefAspect / 5.0f, 0.5f);
            const glm::vec2 d = p - centre;
            const float r = glm::length(d);
            height = std::max(height, 0.9f * dome(r / 0.2f));
            height = std::max(height, 0.5f * ridge(r - 0.27f, 0.025f));
            const float angle = std::atan2(d.y, d.x);
            const float stud = std::round(angle / (3.14159265f / 6.0f)) * (3.14159265f / 6.0f);
            const glm::vec2 studCentre = centre + 0.34f * glm::vec2(std::cos(stud), std::sin(stud));
            height = std::max(height, 0.6f * dome(glm::length(p - studCentre) / 0.03f));
        }
        // A hammered surface between the shapes.
        height += 0.05f * tiledFbm(uv, 32, 3, 77u);
        return glm::vec4(glm::vec3(std::min(height, 1.0f)), 1.0f);
    });
}

}  // namespace scenegen
