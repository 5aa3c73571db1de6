#pragma once
// Golden-image comparison with explicit tolerances; actual and diff images
// are written next to the test output whenever the comparison runs.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "reflect/image/image_io.h"

namespace test {

struct ImageTolerance {
    int maxChannelDifference = 12;       // a pixel differs when any channel is off by more
    double maxDifferingFraction = 0.005;  // of all pixels
    double maxMeanDifference = 1.0;       // mean absolute channel difference, in bytes
};

struct ImageComparison {
    bool sizeMatches = false;
    double differingFraction = 1.0;
    double meanDifference = 255.0;
    bool passes(const ImageTolerance& t) const {
        return sizeMatches && differingFraction <= t.maxDifferingFraction && meanDifference <= t.maxMeanDifference;
    }
};

ImageComparison compareImages(const engine::Pixels& actual, const engine::Pixels& expected, int maxChannelDifference,
                              engine::Pixels* diff);

// Compares `actual` with tests/golden/<name>.png; writes <name>-actual.png and
// <name>-diff.png into `outputDir`. With REFLECT_UPDATE_GOLDEN=1 in the
// environment it writes the reference instead and passes.
::testing::AssertionResult matchesGolden(const engine::Pixels& actual, const std::string& name,
                                         const std::filesystem::path& outputDir, const ImageTolerance& tolerance);

}  // namespace test
