#include "reflect/image/image_difference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "reflect/base/error.h"

namespace engine {
namespace {

// A heat ramp over 0..255: black, blue, red, yellow, white at equal steps
// of the square root, so that differences of a few levels show.
void heat(int value, uint8_t* out) {
    static const int stops[5][3] = {{0, 0, 0}, {0, 0, 255}, {255, 0, 0}, {255, 255, 0}, {255, 255, 255}};
    const float t = std::sqrt(float(value) / 255.0f) * 4.0f;
    const int i = std::min(3, int(t));
    const float f = t - float(i);
    for (int c = 0; c < 3; ++c) out[c] = uint8_t(std::lround(stops[i][c] + f * float(stops[i + 1][c] - stops[i][c])));
    out[3] = 255;
}

}  // namespace

ImageDifference compareImages(const Pixels& image, const Pixels& reference, int pixelThreshold) {
    if (image.width != reference.width || image.height != reference.height)
        throw Error("the images differ in size: " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " against the reference's " + std::to_string(reference.width) + "x" +
                    std::to_string(reference.height));
    ImageDifference d;
    d.heatMap.width = image.width;
    d.heatMap.height = image.height;
    d.heatMap.rgba.resize(image.rgba.size());
    const size_t pixels = size_t(image.width) * image.height;
    double absolute = 0.0, squared = 0.0;
    size_t over = 0;
    for (size_t p = 0; p < pixels; ++p) {
        int largest = 0;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(image.rgba[4 * p + c]) - int(reference.rgba[4 * p + c]));
            absolute += diff;
            squared += double(diff) * diff;
            largest = std::max(largest, diff);
        }
        over += largest > pixelThreshold;
        d.largestDifference = std::max(d.largestDifference, largest);
        heat(largest, &d.heatMap.rgba[4 * p]);
    }
    const double samples = double(std::max<size_t>(pixels, 1) * 3);
    d.meanAbsoluteError = absolute / samples;
    d.rootMeanSquareError = std::sqrt(squared / samples);
    d.psnr = d.rootMeanSquareError > 0.0 ? 20.0 * std::log10(255.0 / d.rootMeanSquareError)
                                         : std::numeric_limits<double>::infinity();
    d.fractionOver = double(over) / double(std::max<size_t>(pixels, 1));
    return d;
}

}  // namespace engine
