#include "dynamic_resolution.h"

#include <algorithm>
#include <cmath>

namespace viewer {

DynamicResolution::DynamicResolution(double targetFps) : targetFps_(std::max(0.0, targetFps)) {}

void DynamicResolution::update(double frameMs, bool moving, double nowSeconds) {
    now_ = nowSeconds;
    if (moving) lastMotion_ = nowSeconds;
    if (!enabled() || nowSeconds - lastMotion_ >= kStillSeconds) {
        scale_ = 1.0f;
        return;
    }
    if (frameMs <= 0.0) return;
    // The main and post passes cost about what they draw, the square of the
    // scale; half the step toward the estimate damps the loop.
    const double estimate = double(scale_) * std::sqrt(budgetMs() / frameMs);
    const double damped = scale_ + 0.5 * (estimate - scale_);
    const double stepped = std::round(damped / kStep) * kStep;
    scale_ = float(std::clamp(stepped, double(kFloor), 1.0));
}

uint32_t DynamicResolution::probeFaces(uint32_t cap, uint32_t totalFaces, uint32_t lastFaces, double lastProbeMs,
                                       double lastOtherMs) {
    if (lastFaces > 0) {
        const double perFace = lastProbeMs / lastFaces;
        msPerFace_ = msPerFace_ > 0.0 ? 0.5 * (msPerFace_ + perFace) : perFace;
    }
    if (!enabled() || now_ - lastMotion_ >= kStillSeconds || msPerFace_ <= 0.0) return cap;
    // Where the rest of the frame alone is over budget, fewer faces cannot
    // make the frame fit: they would only leave reflections staler.
    const double left = budgetMs() - lastOtherMs;
    if (left <= 0.0) return cap;
    const uint32_t fit = uint32_t(left / msPerFace_);
    const uint32_t limit = cap == 0 ? std::max(totalFaces, 1u) : cap;
    return std::clamp<uint32_t>(fit, 1, limit);
}

}  // namespace viewer
