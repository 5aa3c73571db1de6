#include "image/png_codec.h"

#include <cstdio>
#include <cstring>

#include <png.h>
#include <zlib.h>  // Z_RLE

namespace engine {

namespace {

// libpng reports errors by longjmp to the setjmp in the function that called
// it. Every object with a destructor is made before that setjmp, so the jump
// skips none; the message is copied into a buffer made there too (nothing
// that could throw may run in a C library's frames).
struct ErrorMessage {
    char text[256] = "";
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
    std::snprintf(static_cast<ErrorMessage*>(png_get_error_ptr(png))->text, sizeof(ErrorMessage::text), "%s", message);
    png_longjmp(png, 1);
}

// Warnings are about ancillary chunks, which are skipped.
void onPngWarning(png_structp, png_const_charp) {}

struct MemoryInput {
    std::span<const uint8_t> bytes;
    size_t offset = 0;
};

void readFromMemory(png_structp png, png_bytep out, size_t count) {
    auto* input = static_cast<MemoryInput*>(png_get_io_ptr(png));
    if (count > input->bytes.size() - input->offset) png_error(png, "the file ends before its image data does");
    std::memcpy(out, input->bytes.data() + input->offset, count);
    input->offset += count;
}

// libpng's structs for one read or one write, destroyed however it ends.
class PngStructs {
public:
    enum class Use { Read, Write };
    PngStructs(Use use, ErrorMessage& error) : use_(use) {
        png_ = use == Use::Read ? png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning)
                                : png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
        if (png_) info_ = png_create_info_struct(png_);
        if (!png_ || !info_) throw ImageCodecError("out of memory for libpng");
    }
    ~PngStructs() {
        if (use_ == Use::Read)
            png_destroy_read_struct(&png_, &info_, nullptr);
        else
            png_destroy_write_struct(&png_, &info_);
    }
    PngStructs(const PngStructs&) = delete;
    PngStructs& operator=(const PngStructs&) = delete;
    png_structp png() const { return png_; }
    png_infop info() const { return info_; }

private:
    Use use_;
    png_structp png_ = nullptr;
    png_infop info_ = nullptr;
};

// Asks libpng for 8-bit RGBA whatever the file holds.
void requestRgba8(png_structp png, png_infop info) {
    const int colourType = png_get_color_type(png, info);
    const int bitDepth = png_get_bit_depth(png, info);
    if (colourType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colourType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
    const bool transparentColour = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (transparentColour) png_set_tRNS_to_alpha(png);
    if (bitDepth == 16) png_set_scale_16(png);
    if ((colourType & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
    if ((colourType & PNG_COLOR_MASK_ALPHA) == 0 && !transparentColour) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
}

}  // namespace

void decodePng(std::span<const uint8_t> bytes, uint32_t maxDimension, const RgbaDestination& destination) {
    ErrorMessage error;
    const PngStructs reader(PngStructs::Use::Read, error);
    MemoryInput input{bytes};
    png_structp png = reader.png();
    png_infop info = reader.info();
    if (setjmp(png_jmpbuf(png))) throw ImageCodecError(error.text);

    png_set_read_fn(png, &input, readFromMemory);
    png_read_info(png, info);
    checkImageSize(png_get_image_width(png, info), png_get_image_height(png, info), maxDimension);
    requestRgba8(png, info);
    const int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const uint32_t width = png_get_image_width(png, info);
    const uint32_t height = png_get_image_height(png, info);
    const size_t rowBytes = size_t{width} * 4;
    if (png_get_rowbytes(png, info) != rowBytes) png_error(png, "cannot be converted to 8-bit RGBA");

    // An interlaced image is read a pass at a time into the same rows.
    uint8_t* const pixels = destination(width, height);
    for (int pass = 0; pass < passes; ++pass)
        for (uint32_t y = 0; y < height; ++y) png_read_row(png, pixels + y * rowBytes, nullptr);
}

void encodePng(std::FILE* file, const Pixels& pixels, bool keepAlpha) {
    ErrorMessage error;
    const PngStructs writer(PngStructs::Use::Write, error);
    png_structp png = writer.png();
    png_infop info = writer.info();
    if (setjmp(png_jmpbuf(png))) throw ImageCodecError(error.text);

    png_init_io(png, file);
    // Each byte less the same byte of the pixel to its left, then zlib's run
    // lengths (whatever the level above 0): the fastest encoding measured,
    // and for a render a smaller file than zlib's fastest level with
    // libpng's choice of filter per row (1280x720: 30-35 ms and 906 KB,
    // against 50-60 ms and 942 KB).
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_strategy(png, Z_RLE);
    png_set_IHDR(png, info, pixels.width, pixels.height, 8, keepAlpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    // The rows stay RGBA in memory: libpng skips the alpha byte.
    if (!keepAlpha) png_set_filler(png, 0, PNG_FILLER_AFTER);
    for (uint32_t y = 0; y < pixels.height; ++y) png_write_row(png, pixels.at(0, y));
    png_write_end(png, nullptr);
}

}  // namespace engine
