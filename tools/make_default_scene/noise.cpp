#include "noise.h"

#include <cmath>

namespace scenegen {

uint32_t hash2(int32_t x, int32_t y, uint32_t seed) {
    // Two rounds of the "lowbias32" finaliser over a combined key.
    uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
                 seed * 0xcb1ab31fu;
    for (int round = 0; round < 2; ++round) {
        h ^= h >> 16;
        h *= 0x7feb352du;
        h ^= h >> 15;
        h *= 0x846ca68bu;
        h ^= h >> 16;
    }
    return h;
}

float hashUnit(int32_t x, int32_t y, uint32_t seed) {
    return static_cast<float>(hash2(x, y, seed) >> 8) * (1.0f / 16777216.0f);
}

float tiledValueNoise(const glm::vec2& uv, int cells, uint32_t seed) {
    const glm::vec2 p = uv * static_cast<float>(cells);
    const glm::vec2 cell = glm::floor(p);
    const glm::vec2 f = p - cell;
    const glm::vec2 w = f * f * (3.0f - 2.0f * f);  // smoothstep weights
    const auto wrap = [cells](float c) {
        const int i = static_cast<int>(c) % cells;
        return i < 0 ? i + cells : i;
    };
    const int x0 = wrap(cell.x), x1 = wrap(cell.x + 1.0f);
    const int y0 = wrap(cell.y), y1 = wrap(cell.y + 1.0f);
    const float a = hashUnit(x0, y0, seed);
    const float b = hashUnit(x1, y0, seed);
    const float c = hashUnit(x0, y1, seed);
    const float d = hashUnit(x1, y1, seed);
    return glm::mix(glm::mix(a, b, w.x), glm::mix(c, d, w.x), w.y);
}

float tiledFbm(const glm::vec2& uv, int cells, int octaves, uint32_t seed) {
    float sum = 0.0f;
    float weight = 1.0f;
    float total = 0.0f;
    for (int octave = 0; octave < octaves; ++octave) {
        sum += weight * tiledValueNoise(uv, cells << octave, seed + static_cast<uint32_t>(octave) * 101u);
        total += weight;
        weight *= 0.5f;
    }
    return sum / total;
}

}  // namespace scenegen
