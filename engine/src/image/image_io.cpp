#include "reflect/image/image_io.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "reflect/base/error.h"

namespace engine {

// By table: a panorama has millions of bytes.
float srgbByteToLinear(uint8_t value) {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t;
        for (int i = 0; i < 256; ++i) {
            const float c = i / 255.0f;
            t[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        return t;
    }();
    return table[value];
}

bool canWriteImage(const std::filesystem::path& path) {
    return !path.extension().empty() && OIIO::ImageOutput::create(path.string()) != nullptr;
}

void writeImage(const std::filesystem::path& path, const Pixels& pixels, bool keepAlpha) {
    namespace fs = std::filesystem;
    const fs::path directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (!fs::is_directory(directory)) throw Error(path.string() + ": cannot write: directory " + directory.string() + " does not exist");
    auto output = OIIO::ImageOutput::create(path.string());
    if (!output) throw Error(path.string() + ": cannot write this image format (" + OIIO::geterror() + ")");

    // A name unique to this process and call, in the target's own directory so
    // that the rename is atomic.
    static std::atomic<int> counter{0};
    fs::path temporary = path;
    temporary.replace_filename("." + path.filename().string() + ".tmp" + std::to_string(getpid()) + "-" +
                               std::to_string(counter++) + path.extension().string());

    const int channels = keepAlpha ? 4 : 3;
    OIIO::ImageSpec spec(int(pixels.width), int(pixels.height), channels, OIIO::TypeDesc::UINT8);
    // zlib's fastest level: a 1280x720 render encodes in two thirds of the time
    // of level 3 for a file 8% larger.
    spec.attribute("png:compressionLevel", 1);
    std::error_code ignored;
    if (!output->open(temporary.string(), spec)) {
        fs::remove(temporary, ignored);
        throw Error(path.string() + ": cannot write: cannot create a file in " + directory.string());
    }
    // Strides skip the alpha byte when it is dropped.
    bool written = output->write_image(OIIO::TypeDesc::UINT8, pixels.rgba.data(), 4, OIIO::AutoStride, OIIO::AutoStride);
    bool closed = output->close();
    if (!written || !closed) {
        std::string message = output->geterror();
        fs::remove(temporary, ignored);
        throw Error(path.string() + ": cannot write: " + message);
    }
    // On disk before it takes the target's name, so that a crash leaves the
    // old file or the new one, never a torn one.
    if (int fd = ::open(temporary.c_str(), O_RDONLY); fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, ignored);
        throw Error(path.string() + ": cannot write: " + error.message());
    }
}

namespace {

// Opens an image and refuses absurd sizes before any pixels are read.
std::unique_ptr<OIIO::ImageInput> openImage(const std::filesystem::path& path, uint32_t maxDimension) {
    auto input = OIIO::ImageInput::open(path.string());
    if (!input) throw Error(path.string() + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || uint32_t(spec.width) > maxDimension || uint32_t(spec.height) > maxDimension)
        throw Error(path.string() + ": image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                    " pixels; at most " + std::to_string(maxDimension) + " per side are read");
    return input;
}

// Reads the channels there are into `rgba` (width x height x 4 values of T,
// alpha already opaque); grey fills RGB.
template <typename T>
void readRgba(OIIO::ImageInput& input, const std::filesystem::path& path, OIIO::TypeDesc type, T* rgba) {
    const OIIO::ImageSpec& spec = input.spec();
    const int channels = std::min(spec.nchannels, 4);
    if (!input.read_image(0, 0, 0, channels, type, rgba, 4 * sizeof(T)))
        throw Error(path.string() + ": cannot read image: " + input.geterror());
    if (channels <= 2)
        for (size_t i = 0; i < size_t(spec.width) * spec.height * 4; i += 4) {
            if (channels == 2) rgba[i + 3] = rgba[i + 1];
            rgba[i + 1] = rgba[i + 2] = rgba[i];
        }
}

// Half floats on the GPU: NaN, infinite and negative light from a hostile
// file become finite, and a texel brighter than kMaxRadiance is scaled down
// as a whole, keeping its hue.
glm::vec4 finiteRadiance(glm::vec4 texel) {
    for (int c = 0; c < 4; ++c)
        texel[c] = std::isnan(texel[c]) ? 0.0f : std::clamp(texel[c], 0.0f, std::numeric_limits<float>::max());
    const float peak = std::max(texel.r, std::max(texel.g, texel.b));
    if (peak > kMaxRadiance) {
        const glm::vec3 scaled = glm::vec3(texel) * (kMaxRadiance / peak);
        texel = glm::vec4(scaled, std::min(texel.a, 1.0f));
    }
    return texel;
}

}  // namespace

Pixels readImage(const std::filesystem::path& path, uint32_t maxDimension) {
    auto input = openImage(path, maxDimension);
    Pixels pixels;
    pixels.width = uint32_t(input->spec().width);
    pixels.height = uint32_t(input->spec().height);
    pixels.rgba.assign(size_t(pixels.width) * pixels.height * 4, 255);
    readRgba(*input, path, OIIO::TypeDesc::UINT8, pixels.rgba.data());
    return pixels;
}

RadianceImage readRadianceImage(const std::filesystem::path& path, uint32_t maxDimension) {
    auto input = openImage(path, maxDimension);
    const OIIO::ImageSpec& spec = input->spec();
    // Float files (HDR, EXR) hold linear radiance; integer ones (PNG, JPEG)
    // hold sRGB-encoded colour.
    const bool linear = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
                        spec.format.basetype == OIIO::TypeDesc::DOUBLE;
    RadianceImage image;
    image.width = uint32_t(spec.width);
    image.height = uint32_t(spec.height);
    image.rgba.assign(size_t(spec.width) * spec.height, glm::vec4(1.0f));
    if (!linear) {
        std::vector<uint8_t> bytes(image.rgba.size() * 4, 255);
        readRgba(*input, path, OIIO::TypeDesc::UINT8, bytes.data());
        for (size_t i = 0; i < image.rgba.size(); ++i)
            image.rgba[i] = glm::vec4(srgbByteToLinear(bytes[4 * i]), srgbByteToLinear(bytes[4 * i + 1]),
                                      srgbByteToLinear(bytes[4 * i + 2]), bytes[4 * i + 3] / 255.0f);
        return image;
    }
    // Straight into the result: a large float panorama is big enough once.
    readRgba(*input, path, OIIO::TypeDesc::FLOAT, &image.rgba[0].x);
    for (glm::vec4& texel : image.rgba) texel = finiteRadiance(texel);
    return image;
}

}  // namespace engine
