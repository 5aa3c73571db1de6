#include "image/jpeg_codec.h"

#include <csetjmp>

// jpeglib.h needs FILE and size_t declared first.
#include <cstddef>
#include <cstdio>
#include <jerror.h>
#include <jpeglib.h>

namespace engine {

namespace {

// A progressive JPEG's scans each refine the whole image: a hostile file with
// thousands of them decodes for minutes. Real encoders write about ten.
constexpr int kMaxScans = 500;  // as the message in limitScans says

// libjpeg reports errors by longjmp to the setjmp in the function that
// called it. Every object with a destructor is made before that setjmp, so
// the jump skips none.
// The message is copied into the handler: nothing that could throw may run
// in libjpeg's frames.
struct ErrorHandler {
    jpeg_error_mgr manager{};
    std::jmp_buf jump{};
    char message[JMSG_LENGTH_MAX] = "";
};

[[noreturn]] void fail(j_common_ptr codec, const char* message) {
    auto* handler = reinterpret_cast<ErrorHandler*>(codec->err);
    std::snprintf(handler->message, sizeof handler->message, "%s", message);
    std::longjmp(handler->jump, 1);
}

[[noreturn]] void onJpegError(j_common_ptr codec) {
    char message[JMSG_LENGTH_MAX];
    codec->err->format_message(codec, message);
    fail(codec, message);
}

// Corrupt-data warnings are tolerated (real files have extraneous bytes and
// the like) except the data ending early, which would leave rows of grey.
void onJpegMessage(j_common_ptr codec, int level) {
    if (level < 0 && codec->err->msg_code == JWRN_JPEG_EOF) fail(codec, "the file ends before its image data does");
}

void limitScans(j_common_ptr codec) {
    auto* decompress = reinterpret_cast<j_decompress_ptr>(codec);
    if (decompress->input_scan_number > kMaxScans) fail(codec, "it has more than 500 progressive scans");
}

void installErrorHandler(ErrorHandler& handler) {
    jpeg_std_error(&handler.manager);
    handler.manager.error_exit = onJpegError;
    handler.manager.emit_message = onJpegMessage;
}

// Adobe's CMYK JPEGs store inverted ink amounts; others store them as they are.
void cmykToRgba(uint8_t* pixels, size_t count, bool inverted) {
    for (size_t i = 0; i < count; ++i, pixels += 4) {
        const int k = inverted ? pixels[3] : 255 - pixels[3];
        for (int c = 0; c < 3; ++c) {
            const int ink = inverted ? pixels[c] : 255 - pixels[c];
            pixels[c] = static_cast<uint8_t>((ink * k + 127) / 255);
        }
        pixels[3] = 255;
    }
}

struct Decompressor {
    jpeg_decompress_struct codec{};
    ~Decompressor() { jpeg_destroy_decompress(&codec); }
};

struct Compressor {
    jpeg_compress_struct codec{};
    ~Compressor() { jpeg_destroy_compress(&codec); }
};

}  // namespace

void decodeJpeg(std::span<const uint8_t> bytes, uint32_t maxDimension, const RgbaDestination& destination) {
    ErrorHandler handler;
    Decompressor decompressor;
    jpeg_progress_mgr progress{};
    progress.progress_monitor = limitScans;
    jpeg_decompress_struct& codec = decompressor.codec;
    installErrorHandler(handler);
    codec.err = &handler.manager;
    if (setjmp(handler.jump)) throw ImageCodecError(handler.message);

    jpeg_create_decompress(&codec);
    codec.progress = &progress;
    jpeg_mem_src(&codec, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&codec, TRUE);
    checkImageSize(codec.image_width, codec.image_height, maxDimension);
    const bool cmyk = codec.jpeg_color_space == JCS_CMYK || codec.jpeg_color_space == JCS_YCCK;
    codec.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    jpeg_start_decompress(&codec);

    const uint32_t width = codec.output_width;
    const uint32_t height = codec.output_height;
    uint8_t* const pixels = destination(width, height);
    while (codec.output_scanline < height) {
        JSAMPROW row = pixels + size_t{codec.output_scanline} * width * 4;
        jpeg_read_scanlines(&codec, &row, 1);
    }
    if (cmyk) cmykToRgba(pixels, size_t{width} * height, codec.saw_Adobe_marker);
}

void encodeJpeg(std::FILE* file, const Pixels& pixels) {
    ErrorHandler handler;
    Compressor compressor;
    jpeg_compress_struct& codec = compressor.codec;
    installErrorHandler(handler);
    codec.err = &handler.manager;
    if (setjmp(handler.jump)) throw ImageCodecError(handler.message);

    jpeg_create_compress(&codec);
    jpeg_stdio_dest(&codec, file);
    codec.image_width = pixels.width;
    codec.image_height = pixels.height;
    // The rows stay RGBA in memory: libjpeg skips the fourth byte.
    codec.input_components = 4;
    codec.in_color_space = JCS_EXT_RGBX;
    jpeg_set_defaults(&codec);
    jpeg_set_quality(&codec, 95, TRUE);
    for (int c = 0; c < codec.num_components; ++c) codec.comp_info[c].h_samp_factor = codec.comp_info[c].v_samp_factor = 1;
    jpeg_start_compress(&codec, TRUE);
    while (codec.next_scanline < pixels.height) {
        JSAMPROW row = const_cast<uint8_t*>(pixels.at(0, codec.next_scanline));
        jpeg_write_scanlines(&codec, &row, 1);
    }
    jpeg_finish_compress(&codec);
}

}  // namespace engine
