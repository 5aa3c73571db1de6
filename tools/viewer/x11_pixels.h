#pragma once
// The renderer's pixels in an X visual's byte order.

#include <cstdint>

namespace viewer {

// `pixels` RGBA pixels as BGRA: the byte order of a 24-bit BGRX visual in
// 32-bit pixels, least significant byte first (what X11ShmImages serves).
void rgbaToBgra(const void* rgba, void* bgra, uint32_t pixels);

}  // namespace viewer
