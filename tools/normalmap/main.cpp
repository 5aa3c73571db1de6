// normalmap: a grey-scale height map in, a glTF tangent-space normal map out.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "reflect/base/error.h"
#include "reflect/image/image_io.h"
#include "reflect/load/height_to_normal.h"

namespace {

struct Options {
    std::string input;
    std::string output;
    float strength = 2.0f;
    std::optional<engine::HeightBorder> border;  // unset: wrap
    bool help = false;
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

const char* usageText() {
    return R"(usage: reflect-normalmap HEIGHT.png -o NORMAL.png [options]

Turns a grey-scale height map (white = high; the red channel of a colour image)
into a glTF tangent-space normal map: red = right, green = up in the image,
blue = out of the surface.

  -o, --output FILE   normal map to write; the format follows the extension
  --strength S        slope scale: texels of displacement per unit of height
                      difference (default 2; negative turns bumps into dents)
  --wrap              slopes across the border read the opposite edge, for
                      tiling textures (the default)
  --clamp             no slope across the border
  -h, --help          this text
)";
}

float parseStrength(const std::string& text) {
    float value = 0.0f;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        throw UsageError("--strength expects a number, not '" + text + "'");
    return value;
}

void setBorder(Options& options, engine::HeightBorder border) {
    if (options.border && *options.border != border) throw UsageError("--wrap and --clamp exclude each other");
    options.border = border;
}

Options parseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") options.help = true;
        else if (arg == "-o" || arg == "--output") options.output = value();
        else if (arg == "--strength") options.strength = parseStrength(value());
        else if (arg == "--wrap") setBorder(options, engine::HeightBorder::Wrap);
        else if (arg == "--clamp") setBorder(options, engine::HeightBorder::Clamp);
        else if (arg.size() > 1 && arg[0] == '-') throw UsageError("unknown option " + arg + " (see --help)");
        else if (!options.input.empty()) throw UsageError("one height map at a time, not also " + arg);
        else options.input = arg;
    }
    if (options.help) return options;
    if (options.input.empty()) throw UsageError("no height map given (see --help)");
    if (options.output.empty()) throw UsageError("no output given: -o NORMAL.png");
    return options;
}

void run(const Options& options) {
    // Output problems are found before the work, not after it.
    if (const std::string problem = engine::imageFormatProblem(options.output); !problem.empty())
        throw engine::Error(options.output + ": " + problem);
    engine::Pixels pixels = engine::readImage(options.input);
    engine::Image height{options.input, pixels.width, pixels.height, std::move(pixels.rgba)};
    engine::Image normal =
        engine::heightToNormalMap(height, options.strength, options.border.value_or(engine::HeightBorder::Wrap));
    engine::writeImage(options.output, engine::Pixels{normal.width, normal.height, std::move(normal.rgba8)});
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    try {
        options = parseOptions(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "reflect-normalmap: %s\n", e.what());
        return 2;
    }
    if (options.help) {
        std::fputs(usageText(), stdout);
        return 0;
    }
    try {
        run(options);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "reflect-normalmap: %s\n", e.what());
        return 1;
    }
}
