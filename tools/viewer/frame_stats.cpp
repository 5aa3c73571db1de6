#include "frame_stats.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace viewer {

FrameStats::FrameStats() : recent_(kMedianFrames), graphRing_(kGraphFrames), graph_(kGraphFrames) {
    sorted_.reserve(kMedianFrames);
}

void FrameStats::add(double milliseconds) {
    recent_[count_ % kMedianFrames] = milliseconds;
    graphRing_[count_ % kGraphFrames] = float(milliseconds);
    ++count_;
    last_ = milliseconds;
}

double FrameStats::median() const {
    const size_t n = size_t(std::min<uint64_t>(count_, kMedianFrames));
    if (n == 0) return 0.0;
    sorted_.assign(recent_.begin(), recent_.begin() + ptrdiff_t(n));
    auto middle = sorted_.begin() + ptrdiff_t(n / 2);
    std::nth_element(sorted_.begin(), middle, sorted_.end());
    if (n % 2) return *middle;
    const double below = *std::max_element(sorted_.begin(), middle);
    return (below + *middle) * 0.5;
}

const std::vector<float>& FrameStats::graph() {
    const size_t n = size_t(std::min<uint64_t>(count_, kGraphFrames));
    graph_.resize(n);  // within the reserved capacity: no allocation
    for (size_t i = 0; i < n; ++i) graph_[i] = graphRing_[(count_ - n + i) % kGraphFrames];
    return graph_;
}

uint64_t residentMemoryBytes() {
    FILE* file = std::fopen("/proc/self/statm", "r");
    if (!file) return 0;
    unsigned long long size = 0, resident = 0;
    const int read = std::fscanf(file, "%llu %llu", &size, &resident);
    std::fclose(file);
    if (read != 2) return 0;
    return uint64_t(resident) * uint64_t(sysconf(_SC_PAGESIZE));
}

}  // namespace viewer
