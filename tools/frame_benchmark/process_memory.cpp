#include "process_memory.h"

#include <fstream>
#include <sstream>
#include <string>

std::optional<ResidentMemory> residentMemory() {
    std::ifstream status("/proc/self/status");
    if (!status) return std::nullopt;
    ResidentMemory memory;
    bool current = false, peak = false;
    for (std::string line; std::getline(status, line);) {
        std::istringstream fields(line);
        std::string key;
        double kilobytes = 0.0;
        fields >> key >> kilobytes;
        if (key == "VmRSS:") {
            memory.currentMb = kilobytes / 1024.0;
            current = true;
        } else if (key == "VmHWM:") {
            memory.peakMb = kilobytes / 1024.0;
            peak = true;
        }
    }
    if (!current || !peak) return std::nullopt;
    return memory;
}

bool resetPeakResidentMemory() {
    // Writing 5 to clear_refs resets the peak resident set size (Linux 4.0).
    std::ofstream clearRefs("/proc/self/clear_refs");
    clearRefs << "5";
    clearRefs.flush();
    return bool(clearRefs);
}
