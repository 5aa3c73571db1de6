#pragma once
// The process's resident memory, from /proc/self/status.

#include <optional>

struct ResidentMemory {
    double currentMb = 0.0;  // VmRSS
    double peakMb = 0.0;     // VmHWM: the most resident since the start or the last resetPeak()
};

// None where /proc/self/status cannot be read (not Linux).
std::optional<ResidentMemory> residentMemory();

// Starts VmHWM again from the current resident size, so that a peak read
// later belongs to what ran since; false where the kernel does not allow it
// (the peak then stays the whole run's).
bool resetPeakResidentMemory();
