#include "reflect/environment/cube_cross.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

// Cell (column, row) of each face in the 4x3 cross.
constexpr int kCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
constexpr const char* kNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// 5x7 glyphs, one row per byte, the top row first, bit 4 the leftmost column.
const uint8_t* glyph(char c) {
    static const uint8_t plus[7] = {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00};
    static const uint8_t minus[7] = {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00};
    static const uint8_t x[7] = {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11};
    static const uint8_t y[7] = {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04};
    static const uint8_t z[7] = {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F};
    switch (c) {
        case '+': return plus;
        case '-': return minus;
        case 'X': return x;
        case 'Y': return y;
        default: return z;
    }
}

uint8_t encodeSrgb(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(encoded * 255.0f));
}

// White text with a black outline, so that it reads on any face.
void drawLabel(Pixels& image, int left, int top, const char* text, int scale) {
    auto set = [&](int x, int y, uint8_t value) {
        if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) return;
        uint8_t* p = &image.rgba[(size_t(y) * image.width + x) * 4];
        p[0] = p[1] = p[2] = value;
    };
    for (int pass = 0; pass < 2; ++pass)
        for (int i = 0; text[i]; ++i) {
            const uint8_t* rows = glyph(text[i]);
            for (int gy = 0; gy < 7; ++gy)
                for (int gx = 0; gx < 5; ++gx) {
                    if (!(rows[gy] & (0x10 >> gx))) continue;
                    const int x0 = left + (i * 6 + gx) * scale, y0 = top + gy * scale;
                    for (int dy = -1; dy <= scale; ++dy)
                        for (int dx = -1; dx <= scale; ++dx) {
                            const bool inside = dx >= 0 && dy >= 0 && dx < scale && dy < scale;
                            if (pass == 0 && !inside) set(x0 + dx, y0 + dy, 0);
                            if (pass == 1 && inside) set(x0 + dx, y0 + dy, 255);
                        }
                }
        }
}

}  // namespace

Pixels cubeCross(const CubeFaces& cube, float exposure) {
    const uint32_t n = cube.size;
    Pixels image;
    image.width = 4 * n;
    image.height = 3 * n;
    image.rgba.assign(size_t(image.width) * image.height * 4, 40);
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    for (int face = 0; face < 6; ++face) {
        const uint32_t left = kCell[face][0] * n, top = kCell[face][1] * n;
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const glm::vec4& texel = cube.levels0[face][size_t(y) * n + x];
                uint8_t* p = &image.rgba[(size_t(top + y) * image.width + left + x) * 4];
                for (int c = 0; c < 3; ++c) p[c] = encodeSrgb(texel[c] * exposure);
            }
        const int scale = std::max(1, int(n) / 64);
        drawLabel(image, int(left) + 2 * scale, int(top) + 2 * scale, kNames[face], scale);
    }
    return image;
}

}  // namespace engine
