#include "dynamic_resolution.h"

#include <algorithm>
#include <cmath>

namespace viewer {

DynamicResolution::DynamicResolution(double targetFps)
    : targetFps_(std::isfinite(targetFps) ? std::max(0.0, targetFps) : 0.0) {}

void DynamicResolution::reset() {
    scale_ = 1.0f;
    probeLevel_ = 0;
    lastMotion_ = -1e9;
}

void DynamicResolution::update(bool moving, double nowSeconds, double measuredMs, float measuredScale) {
    now_ = nowSeconds;
    if (moving) lastMotion_ = nowSeconds;
    if (!enabled() || still()) {
        scale_ = 1.0f;
        probeLevel_ = 0;
        return;
    }
    if (!(measuredMs > 0.0) || !(measuredScale > 0.0f)) {
        // Nothing measured yet: a moving start draws its first frame as
        // one over budget would be, and climbs from there.
        if (!measured_) {
            scale_ = kFloor;
            fitProbeLevel();
        }
        return;
    }
    measured_ = true;
    // The frame's cost goes about with the pixels drawn, the square of the
    // scale it was drawn at (not the scale now: the measurement is late);
    // half the step toward the estimate damps the loop. Going down, the
    // sixteenth below: rounding to the nearest would let half a step toward
    // an estimate less than half a sixteenth lower stay where it is, over
    // the aim, for good.
    const double estimate = double(measuredScale) * std::sqrt(aimMs() / measuredMs);
    const double damped = scale_ + 0.5 * (estimate - scale_);
    const double sixteenths = damped / kStep;
    const double stepped = (estimate < scale_ ? std::floor(sixteenths) : std::round(sixteenths)) * kStep;
    scale_ = float(std::clamp(stepped, double(kFloor), 1.0));
    fitProbeLevel();
}

void DynamicResolution::fitProbeLevel() {
    const float levels = std::log2(1.0f / scale_);  // how much smaller, in powers of two
    const auto nearest = uint32_t(std::lround(levels));
    if (nearest > probeLevel_ || levels < float(probeLevel_) - 0.75f) probeLevel_ = nearest;
}

uint32_t DynamicResolution::probeFaces(uint32_t cap, uint32_t totalFaces, uint32_t measuredFaces,
                                       double measuredProbeMs, double measuredOtherMs, uint32_t outOfDateFaces) {
    if (measuredFaces > 0) {
        const double perFace = measuredProbeMs / measuredFaces;
        msPerFace_ = msPerFace_ > 0.0 ? 0.5 * (msPerFace_ + perFace) : perFace;
    }
    if (!enabled() || still() || scale_ > kFloor || !(msPerFace_ > 0.0)) return cap;
    // Where the rest of the frame alone is over the aim, fewer faces cannot
    // make the frame fit: they would only leave reflections staler.
    const double left = aimMs() - measuredOtherMs;
    if (!(left > 0.0)) return cap;
    const uint32_t limit = cap == 0 ? std::max(totalFaces, 1u) : cap;
    const double fit = std::min(left / msPerFace_, double(limit));
    const uint32_t fresh = (outOfDateFaces + kMostFramesStale - 1) / kMostFramesStale;
    return std::clamp<uint32_t>(uint32_t(fit), std::min(std::max(fresh, 1u), limit), limit);
}

}  // namespace viewer
