#include "noise.h"
#include "procedural_textures.h"

#include <algorithm>
#include <cmath>

namespace scenegen {
namespace {

constexpr int kColumns = 2;  // bricks across one texture
constexpr int kRows = 4;     // courses down one texture
constexpr float kMortarHalfWidth = 0.01f;  // metres; the texture spans 1 m
constexpr float kBrickRelief = 0.01f;      // how far bricks stand out of the mortar
constexpr float kBevelWidth = 0.014f;

struct BrickSample {
    glm::vec3 albedo;
    float height;  // metres (texture-width units)
};

BrickSample sampleBrick(const glm::vec2& uv) {
    const float rowCoord = uv.y * kRows;
    const int row = static_cast<int>(std::floor(rowCoord));
    const float fy = rowCoord - static_cast<float>(row);
    // Running bond: every other course shifts by half a brick.
    const float columnCoord = uv.x * kColumns + ((row % 2) != 0 ? 0.5f : 0.0f);
    const int column = static_cast<int>(std::floor(columnCoord));
    const float fx = columnCoord - static_cast<float>(column);

    const float brickWidth = 1.0f / kColumns;
    const float brickHeight = 1.0f / kRows;
    const float edge = std::min(std::min(fx, 1.0f - fx) * brickWidth, std::min(fy, 1.0f - fy) * brickHeight);
    const float inset = edge - kMortarHalfWidth;
    const float grain = tiledFbm(uv, 16, 4, 21u);

    if (inset <= 0.0f) {
        return {glm::vec3(0.15f, 0.14f, 0.125f) * (0.8f + 0.4f * grain), 0.0015f * grain};
    }

    // Per-brick variation; the column index wraps so the texture tiles.
    const int brickId = column % kColumns;
    const float tone = hashUnit(brickId, row, 22u);
    const float hue = hashUnit(brickId, row, 23u);
    glm::vec3 albedo = glm::mix(glm::vec3(0.20f, 0.075f, 0.045f), glm::vec3(0.24f, 0.12f, 0.07f), hue);
    albedo *= 0.75f + 0.45f * tone;
    albedo *= 0.8f + 0.4f * tiledFbm(uv, 8, 3, 24u);

    // A rounded shoulder: a quarter circle over the bevel width.
    const float s = std::min(inset / kBevelWidth, 1.0f);
    const float shoulder = std::sqrt(1.0f - (1.0f - s) * (1.0f - s));
    const float pitting = 0.0012f * (grain - 0.5f);
    return {albedo, kBrickRelief * shoulder + pitting};
}

}  // namespace

BrickTextures makeBrickTextures(int size) {
    BrickTextures textures;
    textures.baseColor = renderPattern("brick_basecolor.png", size, 3, ColorEncoding::Srgb,
                                       [](const glm::vec2& uv) { return glm::vec4(sampleBrick(uv).albedo, 1.0f); });
    textures.normal = renderNormalMap("brick_normal.png", size,
                                      [](const glm::vec2& uv) { return sampleBrick(uv).height; });
    return textures;
}

}  // namespace scenegen
