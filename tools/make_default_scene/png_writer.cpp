#include "png_writer.h"

#include <stdexcept>
#include <string>

#include <OpenImageIO/imageio.h>

namespace scenegen {

void writePng(const TextureImage& image, const std::filesystem::path& path) {
    const std::string file = path.string();
    auto out = OIIO::ImageOutput::create("png");
    if (!out) {
        throw std::runtime_error("cannot create a PNG writer: " + OIIO::geterror());
    }
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    if (image.encoding == ColorEncoding::Srgb) {
        spec.attribute("oiio:ColorSpace", "sRGB");
    }
    // Data textures carry no colour-space tag at all: a gAMA chunk would
    // invite viewers and some loaders to re-curve normals and roughness.
    spec.attribute("png:compressionLevel", 9);
    if (!out->open(file, spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) ||
        !out->close()) {
        throw std::runtime_error("cannot write " + file + ": " + out->geterror());
    }
}

}  // namespace scenegen
