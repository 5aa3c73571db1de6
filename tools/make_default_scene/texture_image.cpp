#include "texture_image.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace scenegen {
namespace {

constexpr int kSamplesPerAxis = 4;

float linearToSrgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

uint8_t quantise(float unit) {
    return static_cast<uint8_t>(std::lround(std::clamp(unit, 0.0f, 1.0f) * 255.0f));
}

// Mean of the pattern over texel (x, y) of a size x size image.
template <typename T, typename F>
T supersample(int x, int y, int size, const F& f) {
    T sum(0.0f);
    for (int sy = 0; sy < kSamplesPerAxis; ++sy) {
        for (int sx = 0; sx < kSamplesPerAxis; ++sx) {
            const glm::vec2 uv{(static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / kSamplesPerAxis) / size,
                               (static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / kSamplesPerAxis) / size};
            sum += f(uv);
        }
    }
    return sum / static_cast<float>(kSamplesPerAxis * kSamplesPerAxis);
}

}  // namespace

TextureImage renderPattern(std::string fileName, int size, int channels, ColorEncoding encoding,
                           const Pattern& pattern) {
    TextureImage image;
    image.fileName = std::move(fileName);
    image.width = size;
    image.height = size;
    image.channels = channels;
    image.encoding = encoding;
    image.pixels.reserve(static_cast<size_t>(size) * size * channels);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec4 c = supersample<glm::vec4>(x, y, size, pattern);
            for (int i = 0; i < channels; ++i) {
                const bool color = i < 3;
                const float value = color && encoding == ColorEncoding::Srgb ? linearToSrgb(c[i]) : c[i];
                image.pixels.push_back(quantise(value));
            }
        }
    }
    return image;
}

TextureImage renderNormalMap(std::string fileName, int size,
                             const std::function<float(const glm::vec2& uv)>& height) {
    std::vector<float> heights(static_cast<size_t>(size) * size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            heights[static_cast<size_t>(y) * size + x] = supersample<float>(x, y, size, height);
        }
    }
    const auto at = [&](int x, int y) {
        x = (x + size) % size;
        y = (y + size) % size;
        return heights[static_cast<size_t>(y) * size + x];
    };

    TextureImage image;
    image.fileName = std::move(fileName);
    image.width = size;
    image.height = size;
    image.channels = 3;
    image.encoding = ColorEncoding::Linear;
    image.pixels.reserve(static_cast<size_t>(size) * size * 3);
    const float texelsPerUnit = static_cast<float>(size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float dhdu = (at(x + 1, y) - at(x - 1, y)) * 0.5f * texelsPerUnit;
            // Rows run down the image while tangent-space +Y points up it.
            const float dhdup = -(at(x, y + 1) - at(x, y - 1)) * 0.5f * texelsPerUnit;
            const glm::vec3 n = glm::normalize(glm::vec3(-dhdu, -dhdup, 1.0f));
            for (int i = 0; i < 3; ++i) {
                image.pixels.push_back(quantise(n[i] * 0.5f + 0.5f));
            }
        }
    }
    return image;
}

}  // namespace scenegen
