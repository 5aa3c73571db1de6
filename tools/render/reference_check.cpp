#include "reference_check.h"

#include <cstdio>

#include "common/image_report.h"
#include "reflect/base/error.h"
#include "reflect/image/image_difference.h"

void requireReadableReference(const RenderOptions& options, const std::filesystem::path& output) {
    if (!options.reference.empty() && std::filesystem::path(options.reference) == output)
        throw cli::UsageError("--reference names the output itself");
    std::error_code ec;
    if (!options.reference.empty() && !std::filesystem::is_regular_file(options.reference, ec))
        throw engine::Error("the reference image " + options.reference + " does not exist");
}

int checkAgainstReference(const RenderOptions& options, const engine::Pixels& pixels,
                          const std::filesystem::path& output) {
    if (options.reference.empty()) return 0;
    constexpr int kPixelThreshold = 8;
    const engine::ImageDifference d =
        engine::compareImages(pixels, engine::readImage(options.reference), kPixelThreshold);
    const bool passes = d.rootMeanSquareError <= options.referenceThreshold;
    std::printf("reference %s: %s: %s\n", options.reference.c_str(),
                cli::describeDifference(d, kPixelThreshold).c_str(),
                passes ? "within the threshold" : "above the threshold");
    if (passes) return 0;
    std::filesystem::path diff = output;
    diff.replace_extension(".diff.png");
    engine::writeImage(diff, d.heatMap);
    std::fprintf(stderr, "reflect-render: %s differs from %s by RMSE %.2f, more than %.2f (heat map: %s)\n",
                 output.string().c_str(), options.reference.c_str(), d.rootMeanSquareError, options.referenceThreshold,
                 diff.string().c_str());
    return 1;
}
