#pragma once
// How much of the window the main pass draws, frame by frame: while the
// camera or the scene moves, the largest fraction that keeps the frame
// within the target rate (down to a floor); once everything has been still
// for a moment, all of it. Resolution is the first lever; probe faces are
// cut only at the floor. CPU only: the viewer feeds it each measured frame's
// time and the scale that frame was drawn at (with frames in flight,
// measurements arrive a frame or two late).

#include <cstdint>

namespace viewer {

class DynamicResolution {
public:
    // 5/16 of each side (400x225 in a 1280x720 window). On two lavapipe
    // cores, the default scene's moving frame then takes 70-74 ms against
    // 90-94 ms at a floor of 1/2 (its main pass 19 against 34 ms), and the
    // smaller main pass leaves room to cut probe faces. A floor of 1/4
    // saves another 3 ms and makes edges blocky.
    static constexpr float kFloor = 5.0f / 16.0f;
    // Below full resolution, meshes' levels of detail that stray at most
    // this many drawn pixels (engine::RenderSettings::levelOfDetailPixels).
    static constexpr float kDetailPixels = 1.0f;
    // Full resolution once nothing has moved for this long.
    static constexpr double kStillSeconds = 0.25;
    // Scales are whole sixteenths, so that the drawn size does not jitter.
    static constexpr float kStep = 1.0f / 16.0f;
    // Frames aim this far within the budget: a frame's time varies by some
    // tenth from one to the next on a shared CPU, and a controller aiming
    // at the budget itself would miss it half the time.
    static constexpr double kAim = 0.9;

    // targetFps 0: off, always full resolution.
    explicit DynamicResolution(double targetFps = 0.0);

    // Before a frame: whether anything moves, the clock, and the last
    // measured frame's time with the scale it was drawn at (0 ms: none).
    // Moving before any frame has been measured: the floor (the first
    // frame costs what a moving frame does, not a full-resolution one's
    // several times that).
    void update(bool moving, double nowSeconds, double measuredMs, float measuredScale);
    // Back to full resolution, as after a stop (when the frames cannot be
    // scaled, with FXAA off).
    void reset();
    // For this frame.
    float scale() const { return scale_; }
    double budgetMs() const { return targetFps_ > 0.0 ? 1000.0 / targetFps_ : 0.0; }
    double aimMs() const { return kAim * budgetMs(); }
    bool enabled() const { return targetFps_ > 0.0; }

    // The probe faces this frame may capture, at most `cap` (0: all
    // `totalFaces`). At the floor scale, as many as fit in the aim beside
    // the measured frame's other work, at the measured cost of a face,
    // but never fewer than half the faces last found out of date
    // (`outOfDateFaces`, rounded up), so that no face shows content more
    // than kMostFramesStale frames old, and at least one; otherwise (above
    // the floor, without a budget, while still, or where the other work
    // alone is over the aim, so that fewer faces would not make the frame
    // fit) `cap`.
    uint32_t probeFaces(uint32_t cap, uint32_t totalFaces, uint32_t measuredFaces, double measuredProbeMs,
                        double measuredOtherMs, uint32_t outOfDateFaces);
    static constexpr uint32_t kMostFramesStale = 2;

    // The level probes capture at (engine::RenderSettings::probeCaptureLevel)
    // beside this frame's main pass: as much smaller as the main pass, to
    // the nearest power of two (level 2, a quarter of each side, at the
    // floor). Back to a finer level only a quarter of a level past the
    // rounding point (from 14/16 for full size, from 7/16 for half), so that
    // a scale settling near it does not flip the level each frame, and with
    // it every face captured at the other.
    uint32_t probeCaptureLevel() const { return probeLevel_; }

private:
    bool still() const { return now_ - lastMotion_ >= kStillSeconds; }
    void fitProbeLevel();

    double targetFps_;
    float scale_ = 1.0f;
    uint32_t probeLevel_ = 0;
    double lastMotion_ = -1e9;
    double now_ = 0.0;
    double msPerFace_ = 0.0;  // smoothed
    bool measured_ = false;   // a frame's time has come in
};

}  // namespace viewer
