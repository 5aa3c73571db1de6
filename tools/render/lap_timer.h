#pragma once
// The render tool's phase timings: milliseconds since a mark, which moves on.

#include <chrono>

using Clock = std::chrono::steady_clock;

// The milliseconds from `mark` to now; `mark` becomes now.
inline double millisecondsSince(Clock::time_point& mark) {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - mark).count();
    mark = now;
    return ms;
}
