#include "reflect/load/height_to_normal.h"

#include "reflect/base/huge_pages.h"

#include <cmath>
#include <string>

#include "reflect/base/error.h"

namespace engine {
namespace {

// The index after i along an axis of `size` texels, past the end per `border`.
uint32_t nextIndex(uint32_t i, uint32_t size, HeightBorder border) {
    if (i + 1 < size) return i + 1;
    return border == HeightBorder::Wrap ? 0 : i;
}

// A unit-vector component in [-1, 1] as an unsigned normalised byte:
// round((c * 0.5 + 0.5) * 255), half up. The value is never negative, so
// truncating after adding one half rounds. std::lround is a library call per
// component and made the whole conversion about four times slower.
uint8_t encodeComponent(float c) { return uint8_t(c * 127.5f + 128.0f); }

void storeNormal(float redSlope, float greenSlope, uint8_t* texel) {
    const float inverseLength = 1.0f / std::sqrt(redSlope * redSlope + greenSlope * greenSlope + 1.0f);
    texel[0] = encodeComponent(redSlope * inverseLength);
    texel[1] = encodeComponent(greenSlope * inverseLength);
    texel[2] = encodeComponent(inverseLength);
    texel[3] = 255;
}

// One output row from the height row y and the row below it (both red bytes,
// four bytes a texel). Heights are bytes, so the slope scale s / 255 is folded
// into one factor.
void convertRow(const uint8_t* row, const uint8_t* rowBelow, uint32_t width, float scale, HeightBorder border,
                uint8_t* out) {
    for (uint32_t x = 0; x < width; ++x) {
        const float here = row[x * 4];
        const float du = float(row[nextIndex(x, width, border) * 4]) - here;
        const float dv = float(rowBelow[x * 4]) - here;
        // Green is image-up, the opposite of +v: see the header.
        storeNormal(-scale * du, scale * dv, out + size_t(x) * 4);
    }
}

}  // namespace

Image heightToNormalMap(const Image& height, float strength, HeightBorder border) {
    const size_t texels = size_t(height.width) * height.height;
    if (height.rgba8.size() != texels * 4)
        throw Error(height.name + ": height map holds " + std::to_string(height.rgba8.size()) + " bytes, not the " +
                    std::to_string(texels * 4) + " of " + std::to_string(height.width) + "x" +
                    std::to_string(height.height) + " RGBA texels");
    Image normal;
    normal.name = height.name;
    normal.width = height.width;
    normal.height = height.height;
    resizeWithHugePages(normal.rgba8, texels * 4);
    const size_t rowBytes = size_t(height.width) * 4;
    const float scale = strength / 255.0f;
    for (uint32_t y = 0; y < height.height; ++y) {
        const uint8_t* row = height.rgba8.data() + y * rowBytes;
        const uint8_t* rowBelow = height.rgba8.data() + nextIndex(y, height.height, border) * rowBytes;
        convertRow(row, rowBelow, height.width, scale, border, normal.rgba8.data() + y * rowBytes);
    }
    return normal;
}

}  // namespace engine
