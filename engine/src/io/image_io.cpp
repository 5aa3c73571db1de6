#include "engine/image_io.h"

#include <atomic>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "engine/error.h"

namespace engine {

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

Pixels readImage(const std::filesystem::path& path, uint32_t maxDimension) {
    auto input = OIIO::ImageInput::open(path.string());
    if (!input) throw Error(path.string() + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || uint32_t(spec.width) > maxDimension || uint32_t(spec.height) > maxDimension)
        throw Error(path.string() + ": image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                    " pixels; at most " + std::to_string(maxDimension) + " per side are read");
    Pixels pixels;
    pixels.width = uint32_t(spec.width);
    pixels.height = uint32_t(spec.height);
    pixels.rgba.assign(size_t(spec.width) * spec.height * 4, 255);
    const int channels = std::min(spec.nchannels, 4);
    // Read the channels there are into the RGBA layout; grey fills RGB.
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.rgba.data(), 4))
        throw Error(path.string() + ": cannot read image: " + input->geterror());
    if (channels <= 2)
        for (size_t i = 0; i < pixels.rgba.size(); i += 4) {
            if (channels == 2) pixels.rgba[i + 3] = pixels.rgba[i + 1];
            pixels.rgba[i + 1] = pixels.rgba[i + 2] = pixels.rgba[i];
        }
    return pixels;
}

}  // namespace engine
