#pragma once
// Mip chains built on the CPU, straight into staging memory: the same
// result on every device (blit filtering differs between drivers), and on
// lavapipe far cheaper than blits, whose shaders it compiles on first use.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace engine {

struct MipLevel {
    uint32_t width, height;
    size_t offset;  // bytes from the start of the chain
};

// The levels of a full chain for a width x height RGBA8 image, tightly packed.
std::vector<MipLevel> mipLayout(uint32_t width, uint32_t height);
size_t mipChainBytes(const std::vector<MipLevel>& levels);

// Writes level 0 (copied from `pixels`) and every smaller level (2x2 box
// filter, averaged in linear light when `srgb`) at the layout's offsets.
void writeMipChain(const uint8_t* pixels, bool srgb, const std::vector<MipLevel>& levels, uint8_t* destination);

// The levels below level 0 alone, as writeMipChain makes them, packed from
// `below` on (level i at levels[i].offset - levels[1].offset); nothing for
// a 1x1 image. Level 0 can then be staged from `pixels` piece by piece.
size_t mipTailBytes(const std::vector<MipLevel>& levels);
void writeMipTail(const uint8_t* pixels, bool srgb, const std::vector<MipLevel>& levels, uint8_t* below);

}  // namespace engine
