#include "common/frame_list.h"

#include <charconv>
#include <unordered_set>

#include "common/cli_values.h"

namespace cli {
namespace {

[[noreturn]] void refuse(const std::string& spec, const std::string& why) {
    throw UsageError("--frames " + spec + ": " + why + " (ranges like 1-240, 1-240:2 or 1-30,35,40-50)");
}

uint32_t number(const std::string& spec, std::string_view text) {
    uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
        refuse(spec, "'" + std::string(text) + "' is not a frame number");
    if (value > kMaxFrameNumber) refuse(spec, "frames go up to " + std::to_string(kMaxFrameNumber));
    return value;
}

}  // namespace

std::vector<uint32_t> parseFrameList(const std::string& spec) {
    std::vector<uint32_t> frames;
    std::unordered_set<uint32_t> seen;
    uint64_t counted = 0;
    std::string_view rest = spec;
    while (true) {
        const size_t comma = rest.find(',');
        const std::string_view part = rest.substr(0, comma);
        const size_t colon = part.find(':');
        const std::string_view range = part.substr(0, colon);
        const uint32_t step = colon == std::string_view::npos ? 1 : number(spec, part.substr(colon + 1));
        if (step == 0) refuse(spec, "a step of 0");
        const size_t dash = range.find('-');
        const uint32_t first = number(spec, range.substr(0, dash));
        const uint32_t last = dash == std::string_view::npos ? first : number(spec, range.substr(dash + 1));
        if (last < first) refuse(spec, std::to_string(first) + "-" + std::to_string(last) + " runs backwards");
        // Repeats count too, so that a list of repeats cannot run without end.
        counted += (last - first) / step + 1;
        if (counted > kMaxFrames) refuse(spec, "more than " + std::to_string(kMaxFrames) + " frames");
        for (uint64_t frame = first; frame <= last; frame += step)
            if (seen.insert(uint32_t(frame)).second) frames.push_back(uint32_t(frame));
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    return frames;
}

}  // namespace cli
