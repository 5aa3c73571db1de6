#pragma once
// How the tools state an image's difference from its reference: one line of
// the error measures (engine::compareImages).

#include <string>

#include "reflect/image/image_difference.h"

namespace cli {

// "MAE 0.41, RMSE 1.20, PSNR 46.5 dB, 0.31% of pixels over 8 (largest 40)"
std::string describeDifference(const engine::ImageDifference& d, int pixelThreshold);

}  // namespace cli
