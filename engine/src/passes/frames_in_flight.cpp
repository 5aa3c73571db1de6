#include "reflect/passes/frames_in_flight.h"

namespace engine {

FramesInFlight::FramesInFlight(const Context& context, uint32_t count) {
    slots_.reserve(count);
    for (uint32_t i = 0; i < count; ++i) slots_.emplace_back(context);
}

void FramesInFlight::submit(std::span<const SemaphoreAtStages> waits, std::span<const SemaphoreAtStages> signals) {
    slots_[current_].submit(waits, signals);
    current_ = (current_ + 1) % count();
}

}  // namespace engine
