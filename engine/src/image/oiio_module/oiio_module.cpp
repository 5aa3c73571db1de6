// libreflect_oiio: the module_interface.h functions, through OpenImageIO.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include <OpenImageIO/filesystem.h>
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

// Straight alpha, as the built-in codecs and glTF have it: OpenImageIO
// would otherwise premultiply.
OIIO::ImageSpec straightAlpha() {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

// 8-bit RGBA from premultiplied to straight alpha (what was under alpha 0 is lost).
void unpremultiply(uint8_t* rgba, size_t pixels) {
    for (size_t i = 0; i < pixels * 4; i += 4) {
        const unsigned alpha = rgba[i + 3];
        if (alpha == 0 || alpha == 255) continue;
        for (int c = 0; c < 3; ++c) rgba[i + c] = uint8_t(std::min(255u, (rgba[i + c] * 255u + alpha / 2) / alpha));
    }
}

int readOpened(OIIO::ImageInput* input, int floatIfLinear, void* context, ReflectImageAllocate allocate, char* error,
               size_t errorSize) {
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
    if (!read) return failWith(input->geterror(), error, errorSize);
    // A plugin that honours the straight-alpha request says so in the spec;
    // the others (WebP's, in OpenImageIO 2.4) premultiplied.
    if (!isFloat && spec.nchannels >= 4 && !spec.get_int_attribute("oiio:UnassociatedAlpha", 0))
        unpremultiply(static_cast<uint8_t*>(pixels), size_t(spec.width) * size_t(spec.height));
    return 0;
}

int readImage(const char* path, int floatIfLinear, void* context, ReflectImageAllocate allocate, char* error,
              size_t errorSize) try {
    const OIIO::ImageSpec config = straightAlpha();
    return readOpened(OIIO::ImageInput::open(path, &config).get(), floatIfLinear, context, allocate, error, errorSize);
} catch (...) {  // nothing may unwind into the caller's C interface
    return failWith("OpenImageIO failed: out of memory or an internal error", error, errorSize);
}

int readMemory(const uint8_t* bytes, size_t size, const char* extension, void* context, ReflectImageAllocate allocate,
               char* error, size_t errorSize) try {
    // The reader only reads: the cast is OpenImageIO's signature.
    OIIO::Filesystem::IOMemReader memory(const_cast<uint8_t*>(bytes), size);
    // Given in the configuration, which a plugin's open() reads it from.
    OIIO::Filesystem::IOProxy* proxy = &memory;
    OIIO::ImageSpec config = straightAlpha();
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto input = OIIO::ImageInput::open(std::string("memory.") + extension, &config);
    return readOpened(input.get(), 0, context, allocate, error, errorSize);
} catch (...) {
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

constexpr ReflectImageModule kModule{readImage, canWrite, writeImage, readMemory};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ReflectImageModule* reflect_image_module_v2(void) {
    return &kModule;
}
