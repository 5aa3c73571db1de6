#pragma once
// The frames of a sequence, as render farms write them: "1-240", every
// second one "1-240:2", lists "1-30,35,40-50" (Flamenco's form), in the
// order given, each frame once.

#include <cstdint>
#include <string>
#include <vector>

namespace cli {

constexpr uint32_t kMaxFrameNumber = 10000000;
constexpr size_t kMaxFrames = 1000000;  // in the list as written, repeats included

// Throws UsageError naming --frames and what it could not read.
std::vector<uint32_t> parseFrameList(const std::string& spec);

}  // namespace cli
