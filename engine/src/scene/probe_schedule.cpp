#include "reflect/scene/probe_schedule.h"

#include <algorithm>

#include "reflect/base/error.h"

namespace engine {

ProbeSchedule::ProbeSchedule(uint32_t probes) : faces_(probes) {}

std::vector<ProbeFace> ProbeSchedule::next(std::span<const FaceKeys> keys, ProbeUpdate policy, uint32_t faceBudget,
                                           uint32_t wholeProbes, uint32_t captureLevel) {
    if (keys.size() != faces_.size())
        throw Error("probe schedule: " + std::to_string(keys.size()) + " probes' keys for " +
                    std::to_string(faces_.size()) + " probes");
    ++frame_;
    std::vector<ProbeFace> chosen, waiting;
    outOfDateFaces_ = 0;
    for (uint32_t probe = 0; probe < faces_.size(); ++probe)
        for (uint32_t face = 0; face < 6; ++face) {
            FaceState& state = faces_[probe][face];
            const bool outOfDate = !state.captured || state.key != keys[probe][face] || state.level > captureLevel;
            outOfDateFaces_ += outOfDate;
            if (outOfDate && state.outOfDateSince == 0) state.outOfDateSince = frame_;
            if (!outOfDate) state.outOfDateSince = 0;
            if (!state.captured)
                chosen.push_back({probe, face});
            else if (policy == ProbeUpdate::Always || (policy == ProbeUpdate::OnChange && outOfDate))
                waiting.push_back({probe, face});
        }
    if (faceBudget > 0 && waiting.size() > faceBudget) {
        // Longest waiting first: since it went out of date, or under Always
        // (where every face is due) since its capture. A stable sort keeps
        // probe and face order among equals.
        const auto dueSince = [&](const ProbeFace& f) {
            const FaceState& state = faces_[f.probe][f.face];
            return policy == ProbeUpdate::Always ? state.capturedAt + 1 : state.outOfDateSince;
        };
        std::stable_sort(waiting.begin(), waiting.end(),
                         [&](const ProbeFace& a, const ProbeFace& b) { return dueSince(a) < dueSince(b); });
        waiting.resize(faceBudget);
    }
    chosen.insert(chosen.end(), waiting.begin(), waiting.end());
    for (uint32_t probe = 0; probe < faces_.size() && probe < 32; ++probe) {
        if ((wholeProbes & (1u << probe)) == 0) continue;
        const auto ofProbe = [&](const ProbeFace& f) { return f.probe == probe; };
        if (std::none_of(chosen.begin(), chosen.end(), ofProbe)) continue;
        for (uint32_t face = 0; face < 6; ++face)
            if (std::find(chosen.begin(), chosen.end(), ProbeFace{probe, face}) == chosen.end())
                chosen.push_back({probe, face});
    }
    std::sort(chosen.begin(), chosen.end(),
              [](const ProbeFace& a, const ProbeFace& b) { return a.probe != b.probe ? a.probe < b.probe : a.face < b.face; });
    for (const ProbeFace& face : chosen) {
        FaceState& state = faces_[face.probe][face.face];
        state.captured = true;
        state.level = captureLevel;
        state.key = keys[face.probe][face.face];
        state.outOfDateSince = 0;
        state.capturedAt = frame_;
        ++state.captures;
    }
    capturedFaces_ += chosen.size();
    return chosen;
}

uint32_t ProbeSchedule::coarsestLevel(uint32_t probe) const {
    uint32_t coarsest = 0;
    for (const FaceState& face : faces_.at(probe)) coarsest = std::max(coarsest, face.level);
    return coarsest;
}

uint64_t ProbeSchedule::framesOutOfDate(ProbeFace face) const {
    const FaceState& state = faces_.at(face.probe).at(face.face);
    return state.outOfDateSince == 0 ? 0 : frame_ - state.outOfDateSince + 1;
}

}  // namespace engine
