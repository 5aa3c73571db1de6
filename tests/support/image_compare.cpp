#include "image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "test_support.h"

namespace test {

ImageComparison compareImages(const engine::Pixels& actual, const engine::Pixels& expected, int maxChannelDifference,
                              engine::Pixels* diff) {
    ImageComparison result;
    if (actual.width != expected.width || actual.height != expected.height) return result;
    result.sizeMatches = true;
    if (diff) *diff = actual;
    size_t differing = 0;
    double total = 0.0;
    const size_t pixels = size_t(actual.width) * actual.height;
    for (size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            int d = std::abs(int(actual.rgba[i * 4 + c]) - int(expected.rgba[i * 4 + c]));
            worst = std::max(worst, d);
            total += d;
            // Amplified so that small differences are visible.
            if (diff) diff->rgba[i * 4 + c] = uint8_t(std::min(255, d * 8));
        }
        if (diff) diff->rgba[i * 4 + 3] = 255;
        if (worst > maxChannelDifference) ++differing;
    }
    result.differingFraction = pixels ? double(differing) / double(pixels) : 0.0;
    result.meanDifference = pixels ? total / double(pixels * 3) : 0.0;
    return result;
}

::testing::AssertionResult matchesGolden(const engine::Pixels& actual, const std::string& name,
                                         const std::filesystem::path& outputDir, const ImageTolerance& tolerance) {
    const std::filesystem::path golden = sourceDir() / "tests" / "golden" / (name + ".png");
    engine::writeImage(outputDir / (name + "-actual.png"), actual);
    if (envOr("REFLECT_UPDATE_GOLDEN", "") == "1") {
        engine::writeImage(golden, actual);
        return ::testing::AssertionSuccess() << "reference " << golden << " written";
    }
    if (!std::filesystem::exists(golden))
        return ::testing::AssertionFailure() << "no reference image " << golden
                                             << " (run with REFLECT_UPDATE_GOLDEN=1 to accept the actual image)";
    engine::Pixels expected = engine::readImage(golden);
    engine::Pixels diff;
    ImageComparison c = compareImages(actual, expected, tolerance.maxChannelDifference, &diff);
    if (c.sizeMatches) engine::writeImage(outputDir / (name + "-diff.png"), diff);
    if (c.passes(tolerance)) return ::testing::AssertionSuccess();
    std::ostringstream why;
    why << name << ": " << (c.sizeMatches ? "" : "size differs; ") << c.differingFraction * 100.0
        << "% of pixels differ by more than " << tolerance.maxChannelDifference << " (allowed "
        << tolerance.maxDifferingFraction * 100.0 << "%), mean difference " << c.meanDifference << " (allowed "
        << tolerance.maxMeanDifference << "); see " << (outputDir / (name + "-actual.png")) << " and "
        << (outputDir / (name + "-diff.png"));
    return ::testing::AssertionFailure() << why.str();
}

}  // namespace test
