#include "reflect/base/fault_injection.h"

#include <atomic>
#include <cstdlib>
#include <optional>
#include <string>

namespace engine {
namespace {

struct Injection {
    Fault fault{};
    bool any = false;
    long failingCall = 0;  // for the counted faults, from 1
};

Injection parse() {
    const char* value = std::getenv("REFLECT_INJECT_FAULT");
    if (!value) return {};
    const std::string fault = value;
    const auto counted = [&](const std::string& name, Fault kind) -> std::optional<Injection> {
        if (fault.rfind(name + ":", 0) != 0) return std::nullopt;
        return Injection{kind, true, std::strtol(fault.c_str() + name.size() + 1, nullptr, 10)};
    };
    if (auto injection = counted("device-memory", Fault::DeviceMemory)) return *injection;
    if (auto injection = counted("surface-lost", Fault::SurfaceLost)) return *injection;
    if (fault == "image-decode") return {Fault::ImageDecode, true, 0};
    if (fault == "write-full") return {Fault::WriteFull, true, 0};
    return {};
}

}  // namespace

bool faultInjected(Fault fault) {
    static const Injection injection = parse();
    static std::atomic<long> calls{0};
    if (!injection.any || injection.fault != fault) return false;
    switch (fault) {
        case Fault::DeviceMemory:
        case Fault::SurfaceLost: return ++calls == injection.failingCall;
        case Fault::ImageDecode:
        case Fault::WriteFull: return true;
    }
    return false;
}

}  // namespace engine
