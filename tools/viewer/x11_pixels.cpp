#include "x11_pixels.h"

#include <cstddef>

namespace viewer {

void rgbaToBgra(const void* rgba, void* bgra, uint32_t pixels) {
    // Byte by byte, whatever the host's byte order; the compiler makes it a
    // vector shuffle.
    const auto* from = static_cast<const uint8_t*>(rgba);
    auto* to = static_cast<uint8_t*>(bgra);
    for (size_t i = 0; i < 4 * size_t(pixels); i += 4) {
        to[i] = from[i + 2];
        to[i + 1] = from[i + 1];
        to[i + 2] = from[i];
        to[i + 3] = from[i + 3];
    }
}

}  // namespace viewer
