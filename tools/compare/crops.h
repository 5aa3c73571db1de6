#pragma once
// Parts of images, for looking at where two differ: a rectangle cut out, and
// images laid side by side.

#include <cstdint>
#include <string>
#include <vector>

#include "reflect/image/image_io.h"

namespace compare {

struct Region {
    uint32_t x = 0, y = 0, width = 0, height = 0;
};

// "X,Y,W,H" in pixels; a cli::UsageError naming `option` otherwise.
Region parseRegion(const std::string& option, const std::string& text);

// The region of `image`; an engine::Error where it does not fit inside.
engine::Pixels crop(const engine::Pixels& image, const Region& region);

// The images left to right, top-aligned, with a 4-pixel black gap between.
engine::Pixels sideBySide(const std::vector<const engine::Pixels*>& images);

}  // namespace compare
