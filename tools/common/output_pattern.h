#pragma once
// Output paths with placeholders, for a sequence or several cameras:
// {frame} (the frame number), {frame:04} (zero-padded to 4 digits, any
// width up to 9), {scene} (the scene file's name without its extension) and
// {camera} (the caller's name for the camera: reflect-render gives camera0,
// camera1, ... for --camera N, view for --eye, default otherwise).

#include <cstdint>
#include <string>

namespace cli {

struct OutputNames {
    uint32_t frame = 0;
    std::string scene;
    std::string camera;
};

// Throws UsageError, naming `option`, for an unknown or malformed placeholder.
void checkOutputPattern(const std::string& option, const std::string& pattern);
// Whether the (checked) pattern holds {name}; {frame:0N} counts as "frame".
bool namesPlaceholder(const std::string& pattern, const std::string& name);
std::string expandOutputPattern(const std::string& pattern, const OutputNames& names);

}  // namespace cli
