#include "crops.h"

#include <algorithm>
#include <cstring>

#include "common/cli_values.h"
#include "reflect/base/error.h"

namespace compare {

Region parseRegion(const std::string& option, const std::string& text) {
    long values[4];
    size_t start = 0;
    for (int i = 0; i < 4; ++i) {
        const size_t comma = text.find(',', start);
        if ((i < 3) != (comma != std::string::npos))
            throw cli::UsageError(option + " expects X,Y,W,H, not '" + text + "'");
        const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        values[i] = cli::parseInt(option, part, i < 2 ? 0 : 1, 1 << 16);
        start = comma + 1;
    }
    return {uint32_t(values[0]), uint32_t(values[1]), uint32_t(values[2]), uint32_t(values[3])};
}

engine::Pixels crop(const engine::Pixels& image, const Region& r) {
    if (uint64_t(r.x) + r.width > image.width || uint64_t(r.y) + r.height > image.height)
        throw engine::Error("the region " + std::to_string(r.width) + "x" + std::to_string(r.height) + " at " +
                            std::to_string(r.x) + "," + std::to_string(r.y) + " is not inside the " +
                            std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
    engine::Pixels out{r.width, r.height, std::vector<uint8_t>(size_t(r.width) * r.height * 4)};
    for (uint32_t y = 0; y < r.height; ++y)
        std::memcpy(&out.rgba[size_t(y) * r.width * 4], image.at(r.x, r.y + y), size_t(r.width) * 4);
    return out;
}

engine::Pixels sideBySide(const std::vector<const engine::Pixels*>& images) {
    constexpr uint32_t kGap = 4;
    engine::Pixels out;
    for (const engine::Pixels* image : images) {
        out.width += image->width + (out.width ? kGap : 0);
        out.height = std::max(out.height, image->height);
    }
    out.rgba.assign(size_t(out.width) * out.height * 4, 0);
    for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
    uint32_t left = 0;
    for (const engine::Pixels* image : images) {
        for (uint32_t y = 0; y < image->height; ++y)
            std::memcpy(&out.rgba[(size_t(y) * out.width + left) * 4], image->at(0, y), size_t(image->width) * 4);
        left += image->width + kGap;
    }
    return out;
}

}  // namespace compare
