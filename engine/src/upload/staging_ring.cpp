#include "upload/staging_ring.h"

#include <string>

#include "reflect/base/error.h"
#include "reflect/vulkan/context.h"

namespace engine {
namespace {

// Every piece starts where any copy may start: a multiple of every texel
// size the engine uploads.
constexpr VkDeviceSize kPieceAlignment = 16;

}  // namespace

StagingRing::StagingRing(const Context& context, VkDeviceSize slotBytes)
    : slotBytes_(slotBytes),
      slots_{Slot{Buffer(context, slotBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, BufferLifetime::Transient),
                  FencedCommands(context)},
             Slot{Buffer(context, slotBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, BufferLifetime::Transient),
                  FencedCommands(context)}} {}

void StagingRing::begin(Slot& slot) {
    // Waits for the slot's last submission before its memory is written again.
    slot.commands.begin();
    slot.used = 0;
    slot.recording = true;
}

StagingRing::Piece StagingRing::reserve(VkDeviceSize bytes) {
    if (bytes > slotBytes_)
        throw Error("a staging piece of " + std::to_string(bytes) + " bytes is larger than the slot of " +
                    std::to_string(slotBytes_));
    Slot* slot = &slots_[current_];
    VkDeviceSize offset = (slot->used + kPieceAlignment - 1) / kPieceAlignment * kPieceAlignment;
    if (slot->recording && offset + bytes > slotBytes_) {
        slot->commands.submit();
        slot->recording = false;
        current_ = 1 - current_;
        slot = &slots_[current_];
    }
    if (!slot->recording) {
        begin(*slot);
        offset = 0;
    }
    slot->used = offset + bytes;
    return {static_cast<uint8_t*>(slot->buffer.mapped()) + offset, slot->buffer.handle(), offset,
            slot->commands.commandBuffer()};
}

VkCommandBuffer StagingRing::commands() {
    Slot& slot = slots_[current_];
    if (!slot.recording) begin(slot);
    return slot.commands.commandBuffer();
}

void StagingRing::finish() {
    Slot& slot = slots_[current_];
    if (slot.recording) {
        slot.commands.submit();
        slot.recording = false;
    }
    for (Slot& s : slots_) s.commands.wait();
}

}  // namespace engine
