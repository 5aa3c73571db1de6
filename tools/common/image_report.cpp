#include "common/image_report.h"

#include <cmath>
#include <cstdio>

namespace cli {

std::string describeDifference(const engine::ImageDifference& d, int pixelThreshold) {
    char psnr[32];
    if (std::isinf(d.psnr))
        std::snprintf(psnr, sizeof psnr, "inf");
    else
        std::snprintf(psnr, sizeof psnr, "%.1f", d.psnr);
    char line[256];
    std::snprintf(line, sizeof line, "MAE %.2f, RMSE %.2f, PSNR %s dB, %.2f%% of pixels over %d (largest %d)",
                  d.meanAbsoluteError, d.rootMeanSquareError, psnr, d.fractionOver * 100.0, pixelThreshold,
                  d.largestDifference);
    return line;
}

}  // namespace cli
