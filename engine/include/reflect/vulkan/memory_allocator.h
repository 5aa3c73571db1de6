#pragma once
// Device memory for buffers and images, carved out of a few large blocks
// instead of one vkAllocateMemory per resource: drivers cap the number of
// allocations (maxMemoryAllocationCount may be as low as 4096) and each is a
// trip into the driver. Blocks belong to one memory type and hold either
// buffers or optimal-tiling images, never both, so that
// bufferImageGranularity needs no thought; a large resource gets memory of
// its own (kDedicatedAbove), and so does a short-lived one (ownMemory).
// Host-visible memory is mapped once, when it is made. Allocating and
// freeing are thread-safe; submitting to the context's one queue is not, so
// uploads from two threads at once need a lock of their own.

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <vulkan/vulkan.h>

namespace engine {

// What a block holds: buffers (linear) or optimal-tiling images.
enum class ResourceTiling { Linear, Optimal };

struct MemoryBlock;

// Where one resource's memory lies.
struct MemoryAllocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;       // to bind at
    VkDeviceSize size = 0;
    void* mapped = nullptr;        // the memory at `offset`, where its type is host-visible
    MemoryBlock* block = nullptr;  // the block it shares; null for memory of its own
};

// What the allocator holds at one moment.
struct MemoryUse {
    uint32_t blocks = 0;          // shared blocks, an empty spare included
    uint32_t dedicated = 0;       // allocations of a single resource
    VkDeviceSize blockBytes = 0;  // the shared blocks together
    VkDeviceSize usedBytes = 0;   // of those, what resources asked for
};

class MemoryAllocator {
public:
    // The first block of a memory type and tiling is small, so that a small
    // scene stays small; the next ones double up to the largest size.
    static constexpr VkDeviceSize kFirstBlockSize = VkDeviceSize(8) << 20;
    static constexpr VkDeviceSize kLargestBlockSize = VkDeviceSize(64) << 20;
    // Resources larger than this get memory of their own. Where device
    // memory is host memory (lavapipe), such an allocation comes from and
    // returns to the process's heap, which hands it pages freed a moment
    // before (decoded pixels, a staging buffer) already touched; blocks of
    // textures kept those apart, which raised the peak resident memory of a
    // scene of five 2048x2048 textures by some 60 MB and slowed its upload.
    static constexpr VkDeviceSize kDedicatedAbove = VkDeviceSize(4) << 20;
    static_assert(kDedicatedAbove <= kFirstBlockSize, "whatever a block may hold fits a fresh one");

    MemoryAllocator(VkDevice device, const VkPhysicalDeviceMemoryProperties& properties);
    // Frees the blocks; every resource must have been destroyed before.
    ~MemoryAllocator();
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    // Memory of the first type that `requirements` allows and that has all
    // of `properties`. Throws Error when there is none, or the driver's when
    // the device is out of memory. `ownMemory` gives even a small resource
    // memory of its own, freed with it (for a short-lived one).
    MemoryAllocation allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags properties,
                              ResourceTiling tiling, bool ownMemory = false);
    // Gives back what allocate() returned; the resource bound to it must
    // already be destroyed. An emptied block is kept as its pool's one spare
    // or released.
    void free(const MemoryAllocation& allocation);

    MemoryUse use() const;

private:
    // The blocks of one memory type and tiling.
    struct Pool {
        std::vector<std::unique_ptr<MemoryBlock>> blocks;
    };
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags properties) const;
    MemoryAllocation allocateDedicated(uint32_t type, VkDeviceSize size);
    MemoryBlock& addBlock(uint32_t type, uint32_t pool);
    // vkAllocateMemory, mapped where the type is host-visible.
    VkDeviceMemory allocateMemory(uint32_t type, VkDeviceSize size, void** mapped);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_;
    mutable std::mutex mutex_;
    std::array<Pool, 2 * VK_MAX_MEMORY_TYPES> pools_;  // [type * 2 + tiling]
    uint32_t dedicated_ = 0;
    VkDeviceSize usedBytes_ = 0;
};

}  // namespace engine
