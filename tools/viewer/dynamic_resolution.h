#pragma once
// How much of the window the main pass draws, frame by frame: while the
// camera or the scene moves, the largest fraction that keeps frames within
// the target rate (down to a floor); once everything has been still for a
// moment, all of it. Probe faces are fitted into what the frame leaves.
// CPU only: the viewer feeds it each frame's time and GPU split.

#include <cstdint>

namespace viewer {

class DynamicResolution {
public:
    static constexpr float kFloor = 0.5f;
    // Full resolution once nothing has moved for this long.
    static constexpr double kStillSeconds = 0.25;
    // Scales are whole sixteenths, so that the drawn size does not jitter.
    static constexpr float kStep = 1.0f / 16.0f;

    // targetFps 0: off, always full resolution.
    explicit DynamicResolution(double targetFps = 0.0);

    // After a frame: its time, whether anything moved in it, and the clock.
    void update(double frameMs, bool moving, double nowSeconds);
    // For the next frame.
    float scale() const { return scale_; }
    double budgetMs() const { return targetFps_ > 0.0 ? 1000.0 / targetFps_ : 0.0; }
    bool enabled() const { return targetFps_ > 0.0; }

    // The probe faces the next frame may capture, at most `cap` (0: all
    // `totalFaces`): as many as fit in the budget beside the last frame's
    // other GPU work, at the measured cost of a face, and at least one, so
    // that probes always catch up. Without a budget, while still, or where
    // the other work alone is over budget (fewer faces would not make the
    // frame fit), `cap`.
    uint32_t probeFaces(uint32_t cap, uint32_t totalFaces, uint32_t lastFaces, double lastProbeMs, double lastOtherMs);

private:
    double targetFps_;
    float scale_ = 1.0f;
    double lastMotion_ = -1e9;
    double now_ = 0.0;
    double msPerFace_ = 0.0;  // smoothed
};

}  // namespace viewer
