#include "x11_pixels.h"

#include <cstddef>
#include <cstring>

namespace viewer {

void rgbaToBgra(const void* rgba, void* bgra, uint32_t pixels) {
    // Four bytes at a time: the compiler makes it a vector shuffle, about
    // as fast as memcpy.
    for (uint32_t i = 0; i < pixels; ++i) {
        uint32_t p;
        std::memcpy(&p, static_cast<const char*>(rgba) + 4 * size_t(i), 4);
        p = (p & 0xff00ff00u) | ((p >> 16) & 0xffu) | ((p & 0xffu) << 16);
        std::memcpy(static_cast<char*>(bgra) + 4 * size_t(i), &p, 4);
    }
}

}  // namespace viewer
