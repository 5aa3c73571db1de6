#pragma once
// 8-bit texture images and the helpers that turn procedural functions of uv
// into them.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace scenegen {

// How an image's RGB values are meant to be read. Alpha is always linear.
enum class ColorEncoding { Srgb, Linear };

struct TextureImage {
    std::string fileName;  // relative to the glTF file
    int width = 0;
    int height = 0;
    int channels = 0;      // 3 (RGB) or 4 (RGBA)
    ColorEncoding encoding = ColorEncoding::Linear;
    std::vector<uint8_t> pixels;  // rows top to bottom, tightly packed
};

// A pattern: linear RGBA as a function of uv in [0,1)^2 (v down the image).
using Pattern = std::function<glm::vec4(const glm::vec2& uv)>;

// Renders a square image, averaging a 4x4 grid of samples per texel so hard
// pattern edges come out anti-aliased, then quantises with `encoding`.
TextureImage renderPattern(std::string fileName, int size, int channels, ColorEncoding encoding,
                           const Pattern& pattern);

// A tangent-space normal map (OpenGL / glTF convention: +X right along +u,
// +Y toward the top of the image) from a height field given in texture-width
// units, i.e. height 0.01 stands one hundredth of the texture's width proud.
// Slopes come from central differences that wrap around the edges.
TextureImage renderNormalMap(std::string fileName, int size,
                             const std::function<float(const glm::vec2& uv)>& height);

}  // namespace scenegen
