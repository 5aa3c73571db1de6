#include "reflect/passes/frames_in_flight.h"

#include <string>

#include "reflect/base/error.h"

namespace engine {

FramesInFlight::FramesInFlight(const Context& context, uint32_t count) {
    if (count == 0 || count > Renderer::kFramesInFlight)
        throw Error(std::to_string(count) + " frames in flight: the renderer has slots for 1 to " +
                    std::to_string(Renderer::kFramesInFlight));
    slots_.reserve(count);
    for (uint32_t i = 0; i < count; ++i) slots_.emplace_back(context);
}

void FramesInFlight::submit(std::span<const SemaphoreAtStages> waits, std::span<const SemaphoreAtStages> signals) {
    slots_[current_].submit(waits, signals);
    current_ = (current_ + 1) % count();
}

}  // namespace engine
