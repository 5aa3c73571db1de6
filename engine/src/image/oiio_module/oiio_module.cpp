// libreflect_oiio: the module_interface.h functions, through OpenImageIO.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include <OpenImageIO/imageio.h>

#include "image/oiio_module/module_interface.h"

namespace {

int failWith(const std::string& message, char* error, size_t errorSize) {
    std::string line = message.empty() ? "unknown OpenImageIO error" : message;
    std::replace(line.begin(), line.end(), '\n', ' ');
    std::snprintf(error, errorSize, "%s", line.c_str());
    return 1;
}

// Reads the channels there are into `pixels` (4 values of `type` a pixel,
// alpha already opaque); grey fills RGB.
template <typename T>
bool readRgba(OIIO::ImageInput& input, OIIO::TypeDesc type, T* pixels) {
    const OIIO::ImageSpec& spec = input.spec();
    const int channels = std::min(spec.nchannels, 4);
    const size_t count = size_t(spec.width) * size_t(spec.height) * 4;
    const T opaque = type == OIIO::TypeDesc::FLOAT ? T(1) : T(255);
    std::fill(pixels, pixels + count, opaque);
    if (!input.read_image(0, 0, 0, channels, type, pixels, 4 * sizeof(T))) return false;
    if (channels <= 2)
        for (size_t i = 0; i < count; i += 4) {
            if (channels == 2) pixels[i + 3] = pixels[i + 1];
            pixels[i + 1] = pixels[i + 2] = pixels[i];
        }
    return true;
}

int readImage(const char* path, int floatIfLinear, void* context, ReflectImageAllocate allocate, char* error,
              size_t errorSize) try {
    // Straight alpha, as the built-in codecs and glTF have it: OpenImageIO
    // would otherwise premultiply.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) return failWith(OIIO::geterror(), error, errorSize);
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1 || spec.nchannels <= 0)
        return failWith("it has no two-dimensional image", error, errorSize);
    const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
    const bool isFloat =
        floatIfLinear && (base == OIIO::TypeDesc::FLOAT || base == OIIO::TypeDesc::HALF || base == OIIO::TypeDesc::DOUBLE);
    void* pixels = allocate(context, uint32_t(spec.width), uint32_t(spec.height), isFloat);
    if (!pixels) return 1;
    const bool read = isFloat ? readRgba(*input, OIIO::TypeDesc::FLOAT, static_cast<float*>(pixels))
                              : readRgba(*input, OIIO::TypeDesc::UINT8, static_cast<uint8_t*>(pixels));
    return read ? 0 : failWith(input->geterror(), error, errorSize);
} catch (...) {  // nothing may unwind into the caller's C interface
    return failWith("OpenImageIO failed: out of memory or an internal error", error, errorSize);
}

int canWrite(const char* path) try {
    return OIIO::ImageOutput::create(path) != nullptr;
} catch (...) {
    return 0;
}

int writeImage(const char* path, uint32_t width, uint32_t height, int channels, const uint8_t* rgba, char* error,
               size_t errorSize) try {
    auto output = OIIO::ImageOutput::create(path);
    if (!output) return failWith("cannot write this image format (" + OIIO::geterror() + ")", error, errorSize);
    OIIO::ImageSpec spec(int(width), int(height), channels, OIIO::TypeDesc::UINT8);
    if (!output->open(path, spec)) return failWith(output->geterror(), error, errorSize);
    // Strides skip the alpha byte when it is dropped.
    const bool written = output->write_image(OIIO::TypeDesc::UINT8, rgba, 4, OIIO::AutoStride, OIIO::AutoStride);
    const bool closed = output->close();
    return written && closed ? 0 : failWith(output->geterror(), error, errorSize);
} catch (...) {
    return failWith("OpenImageIO failed: out of memory or an internal error", error, errorSize);
}

constexpr ReflectImageModule kModule{readImage, canWrite, writeImage};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ReflectImageModule* reflect_image_module_v1(void) {
    return &kModule;
}
