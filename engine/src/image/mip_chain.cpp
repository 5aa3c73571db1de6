#include "reflect/image/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace engine {
namespace {

constexpr int kEncodeSteps = 8192;  // linear -> sRGB table resolution: under one byte of error

struct SrgbTables {
    std::array<float, 256> toLinear;
    std::array<uint8_t, kEncodeSteps + 1> toSrgb;
};

const SrgbTables& srgbTables() {
    static const SrgbTables tables = [] {
        SrgbTables t;
        for (int i = 0; i < 256; ++i) {
            float c = i / 255.0f;
            t.toLinear[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        for (int i = 0; i <= kEncodeSteps; ++i) {
            float l = float(i) / kEncodeSteps;
            float s = l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
            t.toSrgb[i] = uint8_t(std::lround(std::clamp(s, 0.0f, 1.0f) * 255.0f));
        }
        return t;
    }();
    return tables;
}

// One level from the one above it. Odd sizes drop the last row or column,
// as a 2:1 blit does; a side of 1 stays 1.
void downsample(const uint8_t* src, const MipLevel& from, uint8_t* dst, const MipLevel& to, bool srgb) {
    const SrgbTables& t = srgbTables();
    const uint32_t stepX = from.width > 1 ? 2 : 1, stepY = from.height > 1 ? 2 : 1;
    for (uint32_t y = 0; y < to.height; ++y) {
        const uint8_t* row0 = src + size_t(y * stepY) * from.width * 4;
        const uint8_t* row1 = src + size_t(y * stepY + stepY - 1) * from.width * 4;
        uint8_t* out = dst + size_t(y) * to.width * 4;
        for (uint32_t x = 0; x < to.width; ++x) {
            const uint8_t* p[4] = {row0 + x * stepX * 4, row0 + (x * stepX + stepX - 1) * 4, row1 + x * stepX * 4,
                                   row1 + (x * stepX + stepX - 1) * 4};
            for (int c = 0; c < 3; ++c) {
                if (srgb) {
                    float sum = t.toLinear[p[0][c]] + t.toLinear[p[1][c]] + t.toLinear[p[2][c]] + t.toLinear[p[3][c]];
                    out[x * 4 + c] = t.toSrgb[int(sum * (kEncodeSteps / 4.0f) + 0.5f)];
                } else {
                    out[x * 4 + c] = uint8_t((p[0][c] + p[1][c] + p[2][c] + p[3][c] + 2) / 4);
                }
            }
            out[x * 4 + 3] = uint8_t((p[0][3] + p[1][3] + p[2][3] + p[3][3] + 2) / 4);  // alpha is linear
        }
    }
}

}  // namespace

std::vector<MipLevel> mipLayout(uint32_t width, uint32_t height) {
    std::vector<MipLevel> levels;
    size_t offset = 0;
    for (;;) {
        levels.push_back({width, height, offset});
        offset += size_t(width) * height * 4;
        if (width == 1 && height == 1) break;
        width = std::max(width / 2, 1u);
        height = std::max(height / 2, 1u);
    }
    return levels;
}

size_t mipChainBytes(const std::vector<MipLevel>& levels) {
    const MipLevel& last = levels.back();
    return last.offset + size_t(last.width) * last.height * 4;
}

void writeMipChain(const uint8_t* pixels, bool srgb, const std::vector<MipLevel>& levels, uint8_t* destination) {
    std::memcpy(destination, pixels, size_t(levels[0].width) * levels[0].height * 4);
    if (levels.size() > 1) writeMipTail(pixels, srgb, levels, destination + levels[1].offset);
}

size_t mipTailBytes(const std::vector<MipLevel>& levels) {
    return levels.size() > 1 ? mipChainBytes(levels) - levels[1].offset : 0;
}

void writeMipTail(const uint8_t* pixels, bool srgb, const std::vector<MipLevel>& levels, uint8_t* below) {
    if (levels.size() < 2) return;
    const size_t base = levels[1].offset;
    downsample(pixels, levels[0], below, levels[1], srgb);
    for (size_t i = 2; i < levels.size(); ++i)
        downsample(below + (levels[i - 1].offset - base), levels[i - 1], below + (levels[i].offset - base), levels[i],
                   srgb);
}

}  // namespace engine
