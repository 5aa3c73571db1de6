#include "base/fault_injection.h"

#include <atomic>
#include <cstdlib>
#include <string>

namespace engine {
namespace {

struct Injection {
    bool deviceMemory = false;
    long deviceMemoryCall = 0;  // the failing call, counted from 1
    bool imageDecode = false;
    bool writeFull = false;
};

Injection parse() {
    Injection injection;
    const char* value = std::getenv("REFLECT_INJECT_FAULT");
    if (!value) return injection;
    const std::string fault = value;
    const std::string deviceMemory = "device-memory:";
    if (fault.rfind(deviceMemory, 0) == 0) {
        injection.deviceMemory = true;
        injection.deviceMemoryCall = std::strtol(fault.c_str() + deviceMemory.size(), nullptr, 10);
    }
    injection.imageDecode = fault == "image-decode";
    injection.writeFull = fault == "write-full";
    return injection;
}

}  // namespace

bool faultInjected(Fault fault) {
    static const Injection injection = parse();
    static std::atomic<long> deviceMemoryCalls{0};
    switch (fault) {
        case Fault::DeviceMemory: return injection.deviceMemory && ++deviceMemoryCalls == injection.deviceMemoryCall;
        case Fault::ImageDecode: return injection.imageDecode;
        case Fault::WriteFull: return injection.writeFull;
    }
    return false;
}

}  // namespace engine
