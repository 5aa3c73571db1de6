#pragma once
// Which probe faces a frame captures. A face's capture depends only on what
// it sees, summed up by the caller in a content key (the face's uniforms, the
// draws in its frustum with their transforms, the static environment): a
// face whose key is what it was at its last capture is up to date. The
// schedule keeps, per face, that key, since when it has waited, and the level
// it was captured at (0: full size; L: coarse, at size >> L): a capture is
// out of date as soon as a frame asks for a finer level.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace engine {

enum class ProbeUpdate {
    Always,    // every face, every frame (oldest capture first, under a budget)
    OnChange,  // the faces whose content key changed since their capture
    Once,      // each face once, then never again
};

struct ProbeFace {
    uint32_t probe = 0;
    uint32_t face = 0;  // cube face, +X -X +Y -Y +Z -Z
    bool operator==(const ProbeFace&) const = default;
};

using FaceKeys = std::array<uint64_t, 6>;

class ProbeSchedule {
public:
    explicit ProbeSchedule(uint32_t probes = 0);

    // This frame's faces to capture, given every face's content key, in
    // probe and face order; they count as captured with those keys from now
    // on. A face never captured is always taken (a probe is never shown
    // black); of the others at most `faceBudget` (0: no limit), those that
    // have waited longest first, so that with D faces out of date no face
    // waits more than ceil(D / faceBudget) frames. Probe p with bit p of
    // `wholeProbes` is drawn whole (a paraboloid map drawn directly): a face
    // of it chosen brings its five others, beyond the budget. The faces
    // chosen are captured at `captureLevel`.
    std::vector<ProbeFace> next(std::span<const FaceKeys> keys, ProbeUpdate policy, uint32_t faceBudget,
                                uint32_t wholeProbes = 0, uint32_t captureLevel = 0);

    // Faces captured since the schedule was made, in all and of one face:
    // what tests count.
    uint64_t capturedFaces() const { return capturedFaces_; }
    uint64_t captures(ProbeFace face) const { return faces_.at(face.probe).at(face.face).captures; }
    // Frames the face has shown out-of-date content for, up to now (0: its
    // capture is current).
    uint64_t framesOutOfDate(ProbeFace face) const;
    // Faces whose content was out of date (or never captured) when the last
    // frame was scheduled, whether captured then or not: what a face budget
    // has to keep up with.
    uint32_t outOfDateFaces() const { return outOfDateFaces_; }
    // The coarsest level a face of `probe` holds its capture at (0: every face full size).
    uint32_t coarsestLevel(uint32_t probe) const;

private:
    struct FaceState {
        bool captured = false;
        uint32_t level = 0;
        uint64_t key = 0;
        uint64_t outOfDateSince = 0;  // the frame it first went out of date (its key, or a finer level asked)
        uint64_t capturedAt = 0;  // the frame of its last capture
        uint64_t captures = 0;
    };
    std::vector<std::array<FaceState, 6>> faces_;
    uint64_t frame_ = 0;  // frames scheduled so far
    uint64_t capturedFaces_ = 0;
    uint32_t outOfDateFaces_ = 0;
};

}  // namespace engine
