#pragma once
// Uploads through two host-visible staging buffers of a fixed size that take
// turns: the CPU fills one while the device copies out of the other. What an
// upload holds in staging memory is then two slots, however large the scene;
// a buffer as large as the largest mip chain (85 MiB for a 4096x4096
// texture) would count, on lavapipe, in the process's resident memory.

#include <array>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/fenced_commands.h"
#include "reflect/vulkan/resources.h"

namespace engine {

class Context;

class StagingRing {
public:
    // Room for `bytes` in the slot being filled, and the command buffer that
    // copies out of it; the copies run once that slot is submitted.
    struct Piece {
        uint8_t* data;
        VkBuffer buffer;
        VkDeviceSize offset;
        VkCommandBuffer cmd;
    };

    StagingRing(const Context& context, VkDeviceSize slotBytes);
    // Waits for what was submitted (an upload abandoned by an exception).
    ~StagingRing() = default;
    StagingRing(const StagingRing&) = delete;
    StagingRing& operator=(const StagingRing&) = delete;

    VkDeviceSize slotBytes() const { return slotBytes_; }
    // At most slotBytes(). When the current slot has no room left, it is
    // submitted and the other one, once the device is done with it, becomes
    // current; what was written into a returned piece must be complete by
    // the next reserve() or finish().
    Piece reserve(VkDeviceSize bytes);
    // The current slot's command buffer, for barriers after the last copy.
    VkCommandBuffer commands();
    // Submits what is recorded and waits until the device has done it all.
    void finish();

private:
    struct Slot {
        Buffer buffer;
        FencedCommands commands;
        VkDeviceSize used = 0;
        bool recording = false;
    };
    void begin(Slot& slot);

    VkDeviceSize slotBytes_;
    std::array<Slot, 2> slots_;
    size_t current_ = 0;
};

}  // namespace engine
