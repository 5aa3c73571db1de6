#pragma once
// How far one 8-bit image is from another (a render from its reference):
// the error measures of image comparison over the RGB channels, in 8-bit
// units, and a heat map of where the difference lies.

#include <cstdint>

#include "reflect/image/image_io.h"

namespace engine {

struct ImageDifference {
    double meanAbsoluteError = 0.0;  // per channel, 0 to 255
    double rootMeanSquareError = 0.0;
    double psnr = 0.0;          // dB against 255; infinite for identical images
    double fractionOver = 0.0;  // of pixels whose largest channel difference exceeds the pixel threshold
    int largestDifference = 0;  // of any channel
    // Each pixel's largest channel difference, black (none) through blue,
    // red and yellow to white (255), in equal steps of its square root.
    Pixels heatMap;
};

// Throws Error when the two differ in size.
ImageDifference compareImages(const Pixels& image, const Pixels& reference, int pixelThreshold);

}  // namespace engine
