#pragma once
// Frame-time statistics for the overlay and the exit line, in fixed storage
// so that a long session does not grow; and the process's resident memory.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace viewer {

class FrameStats {
public:
    static constexpr size_t kGraphFrames = 240;     // the overlay's graph
    static constexpr size_t kMedianFrames = 16384;  // the exit line's median

    FrameStats();
    void add(double milliseconds);

    uint64_t count() const { return count_; }
    double last() const { return last_; }
    // Over the last kMedianFrames frames; 0 before the first.
    double median() const;
    // The last kGraphFrames frame times, oldest first (fewer at the start).
    const std::vector<float>& graph();

private:
    std::vector<double> recent_;  // ring of kMedianFrames
    std::vector<float> graphRing_, graph_;
    mutable std::vector<double> sorted_;
    uint64_t count_ = 0;
    double last_ = 0.0;
};

// Resident set size of this process in bytes, from /proc/self/statm; 0 where
// that cannot be read.
uint64_t residentMemoryBytes();

}  // namespace viewer
