// The bytes X shared memory shows (x11_pixels.h): the renderer's RGBA
// pixels in the visual's BGRX order.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "x11_pixels.h"

namespace {

TEST(X11Pixels, RgbaBecomesBgraPixelByPixel) {
    // Seven pixels: the vector loop's width need not divide them.
    std::array<uint8_t, 28> rgba{}, bgra{};
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(10 * i + 1);
    viewer::rgbaToBgra(rgba.data(), bgra.data(), 7);
    for (size_t p = 0; p < 7; ++p) {
        EXPECT_EQ(bgra[4 * p + 0], rgba[4 * p + 2]) << p;
        EXPECT_EQ(bgra[4 * p + 1], rgba[4 * p + 1]) << p;
        EXPECT_EQ(bgra[4 * p + 2], rgba[4 * p + 0]) << p;
        EXPECT_EQ(bgra[4 * p + 3], rgba[4 * p + 3]) << p;
    }
}

}  // namespace
