#include "raytrace/traced_textures.h"

#include "reflect/environment/cube_filter.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace engine::trace {
namespace {

const std::array<float, 256>& srgbToLinear() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const float c = float(i) / 255.0f;
            t[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        return t;
    }();
    return table;
}

// The texel index along an axis of `size` texels for integer coordinate i.
int wrapIndex(int i, int size, Wrap wrap) {
    switch (wrap) {
        case Wrap::ClampToEdge: return i < 0 ? 0 : i >= size ? size - 1 : i;
        case Wrap::MirroredRepeat: {
            const int period = 2 * size;
            int m = i % period;
            if (m < 0) m += period;
            return m < size ? m : period - 1 - m;
        }
        case Wrap::Repeat:
        default: {
            int m = i % size;
            return m < 0 ? m + size : m;
        }
    }
}

// A coordinate moved by whole periods of its wrap mode (clamped just
// outside the edge for ClampToEdge): the same texels, small numbers.
float reduce(float u, Wrap wrap) {
    switch (wrap) {
        case Wrap::ClampToEdge: return std::clamp(u, -1.0f, 2.0f);
        case Wrap::MirroredRepeat: return u - 2.0f * std::floor(u * 0.5f);
        case Wrap::Repeat:
        default: return u - std::floor(u);
    }
}

glm::vec4 texel(const Image& image, int x, int y, bool srgb) {
    const uint8_t* p = &image.rgba8[(size_t(y) * image.width + size_t(x)) * 4];
    if (!srgb) return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
    const auto& lut = srgbToLinear();
    return {lut[p[0]], lut[p[1]], lut[p[2]], float(p[3]) / 255.0f};
}

}  // namespace

glm::vec4 sampleTexture(const Scene& scene, const Texture& texture, glm::vec2 uv, bool srgb) {
    if (texture.image < 0) return glm::vec4(1.0f);
    const Image& image = scene.images[size_t(texture.image)];
    if (image.width == 0 || image.height == 0 || image.rgba8.size() < size_t(image.width) * image.height * 4)
        return glm::vec4(1.0f);
    const Sampler sampler = texture.sampler >= 0 ? scene.samplers[size_t(texture.sampler)] : Sampler{};
    const int w = int(image.width), h = int(image.height);
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = glm::vec2(0.0f);
    // Into a period of the wrap mode first, so that texel coordinates stay
    // small integers however far out the coordinate is.
    uv = glm::vec2(reduce(uv.x, sampler.wrapS), reduce(uv.y, sampler.wrapT));
    const glm::vec2 position = uv * glm::vec2(w, h);
    if (sampler.magFilter == Filter::Nearest) {
        const int x = wrapIndex(int(std::floor(position.x)), w, sampler.wrapS);
        const int y = wrapIndex(int(std::floor(position.y)), h, sampler.wrapT);
        return texel(image, x, y, srgb);
    }
    const glm::vec2 p = position - 0.5f;
    const glm::vec2 base = glm::floor(p);
    const glm::vec2 f = p - base;
    const int x0 = int(base.x), y0 = int(base.y);
    const int xa = wrapIndex(x0, w, sampler.wrapS), xb = wrapIndex(x0 + 1, w, sampler.wrapS);
    const int ya = wrapIndex(y0, h, sampler.wrapT), yb = wrapIndex(y0 + 1, h, sampler.wrapT);
    const glm::vec4 top = glm::mix(texel(image, xa, ya, srgb), texel(image, xb, ya, srgb), f.x);
    const glm::vec4 bottom = glm::mix(texel(image, xa, yb, srgb), texel(image, xb, yb, srgb), f.x);
    return glm::mix(top, bottom, f.y);
}

glm::vec3 sampleCube(const CubeFaces& cube, const glm::vec3& direction) {
    return sampleCubeFaces(cube.levels0, cube.size, direction);
}

}  // namespace engine::trace
