// The built-in PNG and JPEG codecs: what each file layout decodes to, what
// encoding keeps, and the hostile files they refuse. The fixtures are made
// with libpng and libjpeg directly, in layouts the codecs' own encoders never
// write (16-bit, palettes, interlacing, CMYK, progressive scans).

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <jpeglib.h>
#include <png.h>

#include "image/jpeg_codec.h"
#include "image/png_codec.h"

namespace {

// Bytes written to a FILE*, kept in memory.
class MemoryFile {
public:
    MemoryFile() : file_(open_memstream(&data_, &size_)) {}
    ~MemoryFile() {
        if (file_) std::fclose(file_);
        std::free(data_);
    }
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;
    std::FILE* file() const { return file_; }
    std::vector<uint8_t> bytes() {
        std::fflush(file_);
        return {reinterpret_cast<uint8_t*>(data_), reinterpret_cast<uint8_t*>(data_) + size_};
    }

private:
    char* data_ = nullptr;
    size_t size_ = 0;
    std::FILE* file_;
};

struct Decoded {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

using Decoder = void (*)(std::span<const uint8_t>, uint32_t, const engine::RgbaDestination&);

Decoded decodeWith(Decoder decode, const std::vector<uint8_t>& bytes, uint32_t maxDimension = 16384) {
    Decoded out;
    decode(bytes, maxDimension, [&](uint32_t width, uint32_t height) {
        out.width = width;
        out.height = height;
        out.rgba.assign(size_t{width} * height * 4, 0);
        return out.rgba.data();
    });
    return out;
}

std::string decodeError(Decoder decode, const std::vector<uint8_t>& bytes, uint32_t maxDimension = 16384) {
    try {
        decodeWith(decode, bytes, maxDimension);
    } catch (const engine::ImageCodecError& e) {
        return e.what();
    }
    return "no error";
}

// A PNG in any layout libpng writes; `rows` holds the file's own samples
// (16-bit ones big-endian).
std::vector<uint8_t> writePng(uint32_t width, uint32_t height, int colourType, int bitDepth,
                              const std::vector<uint8_t>& samples, bool interlaced = false,
                              const std::vector<png_color>& palette = {}, const std::vector<uint8_t>& paletteAlpha = {}) {
    MemoryFile memory;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, memory.file());
    png_set_IHDR(png, info, width, height, bitDepth, colourType, interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
    if (!paletteAlpha.empty())
        png_set_tRNS(png, info, paletteAlpha.data(), static_cast<int>(paletteAlpha.size()), nullptr);
    png_write_info(png, info);
    const size_t rowBytes = samples.size() / height;
    std::vector<png_bytep> rows;
    for (uint32_t y = 0; y < height; ++y) rows.push_back(const_cast<png_bytep>(&samples[y * rowBytes]));
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return memory.bytes();
}

// A JPEG at quality 100 without subsampling; progressive where asked
// (libjpeg's standard ten-scan progression). libjpeg marks CMYK as Adobe's
// (whose ink values are inverted) unless told not to.
std::vector<uint8_t> writeJpeg(uint32_t width, uint32_t height, J_COLOR_SPACE space, int components,
                               const std::vector<uint8_t>& samples, bool progressive = false, bool adobeMarker = true) {
    MemoryFile memory;
    jpeg_compress_struct codec{};
    jpeg_error_mgr errors{};
    codec.err = jpeg_std_error(&errors);
    jpeg_create_compress(&codec);
    jpeg_stdio_dest(&codec, memory.file());
    codec.image_width = width;
    codec.image_height = height;
    codec.input_components = components;
    codec.in_color_space = space;
    jpeg_set_defaults(&codec);
    jpeg_set_quality(&codec, 100, TRUE);
    for (int c = 0; c < codec.num_components; ++c) codec.comp_info[c].h_samp_factor = codec.comp_info[c].v_samp_factor = 1;
    if (progressive) jpeg_simple_progression(&codec);
    codec.write_Adobe_marker = adobeMarker;
    jpeg_start_compress(&codec, TRUE);
    while (codec.next_scanline < height) {
        JSAMPROW row = const_cast<JSAMPROW>(&samples[size_t{codec.next_scanline} * width * components]);
        jpeg_write_scanlines(&codec, &row, 1);
    }
    jpeg_finish_compress(&codec);
    jpeg_destroy_compress(&codec);
    return memory.bytes();
}

// An 8x8 pattern of distinct bytes, RGBA.
std::vector<uint8_t> pattern(uint32_t width, uint32_t height) {
    std::vector<uint8_t> rgba(size_t{width} * height * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<uint8_t>((i * 37 + i / 4 * 11) & 0xff);
    return rgba;
}

}  // namespace

TEST(PngCodec, RoundTripsRgbaExactlyAndRgbWithOpaqueAlpha) {
    engine::Pixels pixels{7, 5, pattern(7, 5)};
    for (bool keepAlpha : {true, false}) {
        MemoryFile memory;
        engine::encodePng(memory.file(), pixels, keepAlpha);
        const Decoded decoded = decodeWith(engine::decodePng, memory.bytes());
        ASSERT_EQ(decoded.width, 7u);
        ASSERT_EQ(decoded.height, 5u);
        std::vector<uint8_t> expected = pixels.rgba;
        if (!keepAlpha)
            for (size_t i = 3; i < expected.size(); i += 4) expected[i] = 255;
        EXPECT_EQ(decoded.rgba, expected) << "keepAlpha " << keepAlpha;
    }
}

TEST(PngCodec, SixteenBitChannelsRoundToTheNearestByte) {
    // 0x8100 is 128.498 in 8 bits, 0x8101 is 128.502 (dropping the low byte
    // would make both 129), 0x0080 is 0.498.
    const std::vector<uint8_t> samples = {0x81, 0x00, 0x81, 0x01, 0xff, 0xff, 0x00, 0x80};
    const Decoded grey = decodeWith(engine::decodePng, writePng(4, 1, PNG_COLOR_TYPE_GRAY, 16, samples));
    EXPECT_EQ(grey.rgba, (std::vector<uint8_t>{128, 128, 128, 255, 129, 129, 129, 255, 255, 255, 255, 255, 0, 0, 0, 255}));
}

TEST(PngCodec, PaletteTransparencyBecomesAlphaAndLowBitGreyExpands) {
    const std::vector<png_color> palette = {{255, 0, 0}, {0, 0, 255}};
    // Four 2-bit indices in one byte, left to right: 0, 1, 1, 0.
    const Decoded indexed =
        decodeWith(engine::decodePng, writePng(4, 1, PNG_COLOR_TYPE_PALETTE, 2, {0b00010100}, false, palette, {64}));
    EXPECT_EQ(indexed.rgba, (std::vector<uint8_t>{255, 0, 0, 64, 0, 0, 255, 255, 0, 0, 255, 255, 255, 0, 0, 64}));
    // 1-bit grey: black and white, scaled to 0 and 255.
    const Decoded bits = decodeWith(engine::decodePng, writePng(2, 1, PNG_COLOR_TYPE_GRAY, 1, {0b10000000}));
    EXPECT_EQ(bits.rgba, (std::vector<uint8_t>{255, 255, 255, 255, 0, 0, 0, 255}));
}

TEST(PngCodec, InterlacedDecodesAsTheSameImage) {
    const std::vector<uint8_t> rgba = pattern(13, 11);
    const Decoded plain = decodeWith(engine::decodePng, writePng(13, 11, PNG_COLOR_TYPE_RGBA, 8, rgba));
    const Decoded interlaced = decodeWith(engine::decodePng, writePng(13, 11, PNG_COLOR_TYPE_RGBA, 8, rgba, true));
    EXPECT_EQ(plain.rgba, rgba);
    EXPECT_EQ(interlaced.rgba, rgba);
}

TEST(PngCodec, RefusesOversizedAndTruncatedFiles) {
    const std::vector<uint8_t> png = writePng(13, 11, PNG_COLOR_TYPE_RGBA, 8, pattern(13, 11));
    EXPECT_EQ(decodeError(engine::decodePng, png, 12), "it is 13x11 pixels, more than the 12 allowed per side");
    const std::vector<uint8_t> truncated(png.begin(), png.end() - 40);
    EXPECT_NE(decodeError(engine::decodePng, truncated).find("ends before"), std::string::npos);
}

TEST(JpegCodec, EncodesNearlyLosslesslyWithoutChromaSubsampling) {
    // A smooth image with a sharp red/green edge, which 4:2:0 would blur.
    engine::Pixels pixels{32, 16, std::vector<uint8_t>(32 * 16 * 4, 255)};
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 32; ++x) {
            uint8_t* p = &pixels.rgba[(y * 32 + x) * 4];
            p[0] = x < 16 ? 220 : 20;
            p[1] = x < 16 ? 20 : 220;
            p[2] = static_cast<uint8_t>(y * 12);
        }
    MemoryFile memory;
    engine::encodeJpeg(memory.file(), pixels);
    const Decoded decoded = decodeWith(engine::decodeJpeg, memory.bytes());
    ASSERT_EQ(decoded.width, 32u);
    ASSERT_EQ(decoded.height, 16u);
    for (size_t i = 0; i < decoded.rgba.size(); ++i)
        EXPECT_NEAR(decoded.rgba[i], pixels.rgba[i], i % 4 == 3 ? 0 : 12) << "byte " << i;
}

TEST(JpegCodec, ProgressiveGreyAndCmykBecomeRgba) {
    std::vector<uint8_t> rgb(16 * 8 * 3);
    for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = i % 3 == 0 ? 200 : 40;
    const Decoded progressive = decodeWith(engine::decodeJpeg, writeJpeg(16, 8, JCS_RGB, 3, rgb, true));
    ASSERT_EQ(progressive.rgba.size(), 16u * 8 * 4);
    for (size_t i = 0; i < progressive.rgba.size(); ++i) EXPECT_NEAR(progressive.rgba[i], i % 4 == 0 ? 200 : i % 4 == 3 ? 255 : 40, 3);

    const Decoded grey = decodeWith(engine::decodeJpeg, writeJpeg(8, 8, JCS_GRAYSCALE, 1, std::vector<uint8_t>(64, 90)));
    for (size_t i = 0; i < grey.rgba.size(); ++i) EXPECT_NEAR(grey.rgba[i], i % 4 == 3 ? 255 : 90, 2);

    // 50% cyan and no other ink is R 128, G and B 255, whether the inks are
    // stored as they are or inverted, as Adobe's are.
    for (bool adobe : {false, true}) {
        std::vector<uint8_t> cmyk(8 * 8 * 4);
        for (size_t i = 0; i < cmyk.size(); ++i) cmyk[i] = static_cast<uint8_t>(adobe ? 255 - (i % 4 == 0 ? 127 : 0) : (i % 4 == 0 ? 127 : 0));
        const Decoded print = decodeWith(engine::decodeJpeg, writeJpeg(8, 8, JCS_CMYK, 4, cmyk, false, adobe));
        for (size_t i = 0; i < print.rgba.size(); ++i)
            EXPECT_NEAR(print.rgba[i], i % 4 == 0 ? 128 : 255, 3) << "Adobe " << adobe << ", byte " << i;
    }
}

TEST(JpegCodec, RefusesOversizedTruncatedAndEndlesslyRescannedFiles) {
    const std::vector<uint8_t> rgb(16 * 8 * 3, 100);
    const std::vector<uint8_t> jpeg = writeJpeg(16, 8, JCS_RGB, 3, rgb, true);
    EXPECT_EQ(decodeError(engine::decodeJpeg, jpeg, 15), "it is 16x8 pixels, more than the 15 allowed per side");
    const std::vector<uint8_t> truncated(jpeg.begin(), jpeg.begin() + static_cast<std::ptrdiff_t>(jpeg.size() / 2));
    EXPECT_EQ(decodeError(engine::decodeJpeg, truncated), "the file ends before its image data does");

    // The last scan (from its SOS marker to EOI) repeated 600 times: libjpeg
    // only warns of each repeat, so without a limit this decodes on and on.
    size_t lastScan = 0;
    for (size_t i = 0; i + 1 < jpeg.size(); ++i)
        if (jpeg[i] == 0xff && jpeg[i + 1] == 0xda) lastScan = i;
    ASSERT_GT(lastScan, 0u);
    std::vector<uint8_t> rescanned(jpeg.begin(), jpeg.begin() + static_cast<std::ptrdiff_t>(lastScan));
    for (int i = 0; i < 600; ++i) rescanned.insert(rescanned.end(), jpeg.begin() + static_cast<std::ptrdiff_t>(lastScan), jpeg.end() - 2);
    rescanned.insert(rescanned.end(), {0xff, 0xd9});
    EXPECT_EQ(decodeError(engine::decodeJpeg, rescanned), "it has more than 500 progressive scans");
}
