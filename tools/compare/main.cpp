// compare: how far an image is from its reference (a render from the ray-traced
// truth, say): the error measures, a heat map, and an exit status for scripts.

#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "common/cli_values.h"
#include "common/image_report.h"
#include "crops.h"
#include "reflect/image/image_difference.h"
#include "reflect/image/image_io.h"

namespace {

struct Options {
    std::string image, reference, heatMap, sideBySide;
    std::optional<compare::Region> region;
    double threshold = 2.0;  // RMSE, in 8-bit units
    int pixelThreshold = 8;
    bool help = false;
};

const char* usageText() {
    return R"(usage: reflect-compare IMAGE REFERENCE [--threshold RMSE] [--pixel-threshold N] [--heatmap DIFF.png]
                       [--region X,Y,W,H] [--side-by-side CROPS.png]

Compares two images of the same size over their RGB channels, in 8-bit units,
and prints one line: the mean absolute error, the root mean square error, the
peak signal-to-noise ratio and the share of pixels whose largest channel
difference exceeds the pixel threshold. Exits 0 when the RMSE is at most the
threshold, 1 when it is above (or an image cannot be read), 2 for a bad
command line.

  --threshold RMSE       the largest RMSE that passes (default 2)
  --pixel-threshold N    a pixel differs when a channel differs by more than N
                         (default 8)
  --heatmap FILE         write each pixel's largest channel difference as a
                         heat map: black (none), blue, red, yellow, white (255),
                         in equal steps of its square root (8 is mid-blue)
  --region X,Y,W,H       compare only this rectangle of both images (pixels,
                         from the top left corner); the heat map is of it
  --side-by-side FILE    write the image, the reference and the heat map of
                         what was compared (the region, or all) side by side
  -h, --help             this text
)";
}

Options parseOptions(int argc, char** argv) {
    Options o;
    cli::forEachArgument(argc, argv, [&](const std::string& arg, const std::function<std::string()>& value) {
        if (arg == "-h" || arg == "--help")
            o.help = true;
        else if (arg == "--threshold") {
            o.threshold = cli::parseFloat(arg, value());
            if (!(o.threshold >= 0.0)) throw cli::UsageError("--threshold must not be negative");
        } else if (arg == "--pixel-threshold")
            o.pixelThreshold = int(cli::parseInt(arg, value(), 0, 255));
        else if (arg == "--heatmap")
            o.heatMap = value();
        else if (arg == "--region")
            o.region = compare::parseRegion(arg, value());
        else if (arg == "--side-by-side")
            o.sideBySide = value();
        else if (!arg.empty() && arg[0] == '-')
            return false;
        else if (o.image.empty())
            o.image = arg;
        else if (o.reference.empty())
            o.reference = arg;
        else
            throw cli::UsageError("two images, not also " + arg);
        return true;
    });
    if (!o.help && o.reference.empty()) throw cli::UsageError("two images are needed: IMAGE REFERENCE (see --help)");
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    try {
        options = parseOptions(argc, argv);
    } catch (const cli::UsageError& e) {
        std::fprintf(stderr, "reflect-compare: %s\n", e.what());
        return 2;
    }
    if (options.help) {
        std::fputs(usageText(), stdout);
        return 0;
    }
    try {
        engine::Pixels image = engine::readImage(options.image), reference = engine::readImage(options.reference);
        if (options.region && (image.width != reference.width || image.height != reference.height))
            engine::compareImages(image, reference, options.pixelThreshold);  // says how the sizes differ
        if (options.region) {
            image = compare::crop(image, *options.region);
            reference = compare::crop(reference, *options.region);
        }
        const engine::ImageDifference d = engine::compareImages(image, reference, options.pixelThreshold);
        if (!options.heatMap.empty()) engine::writeImage(options.heatMap, d.heatMap);
        if (!options.sideBySide.empty())
            engine::writeImage(options.sideBySide, compare::sideBySide({&image, &reference, &d.heatMap}));
        const bool passes = d.rootMeanSquareError <= options.threshold;
        std::printf("%s against %s: %s: %s\n", options.image.c_str(), options.reference.c_str(),
                    cli::describeDifference(d, options.pixelThreshold).c_str(),
                    passes ? "within the threshold" : "above the threshold");
        return passes ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "reflect-compare: %s\n", e.what());
        return 1;
    }
}
