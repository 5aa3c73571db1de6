#include "common/anti_aliasing.h"

namespace cli {

AntiAliasingSetup setupOf(AntiAliasing mode) {
    switch (mode) {
        case AntiAliasing::None: return {};
        case AntiAliasing::Fxaa: return {1, true, 1};
        case AntiAliasing::Msaa2: return {2, false, 1};
        case AntiAliasing::Msaa4: return {4, false, 1};
        case AntiAliasing::Msaa8: return {8, false, 1};
        case AntiAliasing::Ssaa2: return {1, false, 2};
        case AntiAliasing::Ssaa4: return {1, false, 4};
    }
    return {};
}

bool forStillsOnly(AntiAliasing mode) { return setupOf(mode).supersampling > 1; }

const std::vector<std::pair<std::string, AntiAliasing>>& antiAliasingNames() {
    static const std::vector<std::pair<std::string, AntiAliasing>> names = {
        {"none", AntiAliasing::None},   {"fxaa", AntiAliasing::Fxaa},   {"msaa2", AntiAliasing::Msaa2},
        {"msaa4", AntiAliasing::Msaa4}, {"msaa8", AntiAliasing::Msaa8}, {"ssaa2", AntiAliasing::Ssaa2},
        {"ssaa4", AntiAliasing::Ssaa4},
    };
    return names;
}

std::string nameOf(AntiAliasing mode) {
    for (const auto& [name, value] : antiAliasingNames())
        if (value == mode) return name;
    return "?";
}

}  // namespace cli
