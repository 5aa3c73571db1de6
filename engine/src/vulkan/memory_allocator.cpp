#include "reflect/vulkan/memory_allocator.h"

#include <algorithm>
#include <optional>

#include "reflect/base/fault_injection.h"
#include "base/range_allocator.h"
#include "reflect/base/error.h"
#include "reflect/base/huge_pages.h"
#include "reflect/vulkan/vk_check.h"

namespace engine {

struct MemoryBlock {
    VkDeviceMemory memory;
    void* mapped;  // the whole block, where host-visible
    uint32_t pool;
    RangeAllocator ranges;
};

MemoryAllocator::MemoryAllocator(VkDevice device, const VkPhysicalDeviceMemoryProperties& properties)
    : device_(device), properties_(properties) {}

MemoryAllocator::~MemoryAllocator() {
    for (Pool& pool : pools_)
        for (const std::unique_ptr<MemoryBlock>& block : pool.blocks) vkFreeMemory(device_, block->memory, nullptr);
}

uint32_t MemoryAllocator::memoryType(uint32_t typeBits, VkMemoryPropertyFlags properties) const {
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & properties) == properties) return i;
    throw Error("no Vulkan memory type with the properties needed");
}

VkDeviceMemory MemoryAllocator::allocateMemory(uint32_t type, VkDeviceSize size, void** mapped) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (faultInjected(Fault::DeviceMemory))
        throwVulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkAllocateMemory (an injected fault)", __FILE__, __LINE__);
    VK_CHECK(vkAllocateMemory(device_, &info, nullptr, &memory));
    *mapped = nullptr;
    if (properties_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        const VkResult result = vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, mapped);
        if (result != VK_SUCCESS) {
            vkFreeMemory(device_, memory, nullptr);
            VK_CHECK(result);
        }
        // Where device memory is host memory (lavapipe, integrated GPUs),
        // huge pages are asked for before anything touches them, so that
        // uploads fault 512 times less often. Most allocations made here are
        // large enough for that: a block, or a resource above kDedicatedAbove.
        adviseHugePages(*mapped, size);
    }
    return memory;
}

MemoryAllocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags properties,
                                           ResourceTiling tiling, bool ownMemory) {
    const uint32_t type = memoryType(requirements.memoryTypeBits, properties);
    std::lock_guard lock(mutex_);
    if (ownMemory || requirements.size > kDedicatedAbove) return allocateDedicated(type, requirements.size);

    const uint32_t poolIndex = type * 2 + (tiling == ResourceTiling::Optimal ? 1 : 0);
    MemoryBlock* home = nullptr;
    std::optional<uint64_t> offset;
    for (const std::unique_ptr<MemoryBlock>& block : pools_[poolIndex].blocks) {
        offset = block->ranges.allocate(requirements.size, requirements.alignment);
        if (offset) {
            home = block.get();
            break;
        }
    }
    if (!home) {
        home = &addBlock(type, poolIndex);
        offset = home->ranges.allocate(requirements.size, requirements.alignment);  // at 0, and it fits
    }
    usedBytes_ += requirements.size;
    void* mapped = home->mapped ? static_cast<uint8_t*>(home->mapped) + *offset : nullptr;
    return {home->memory, *offset, requirements.size, mapped, home};
}

MemoryAllocation MemoryAllocator::allocateDedicated(uint32_t type, VkDeviceSize size) {
    void* mapped = nullptr;
    VkDeviceMemory memory = allocateMemory(type, size, &mapped);
    ++dedicated_;
    return {memory, 0, size, mapped, nullptr};
}

MemoryBlock& MemoryAllocator::addBlock(uint32_t type, uint32_t poolIndex) {
    Pool& pool = pools_[poolIndex];
    const VkDeviceSize size = std::min(kFirstBlockSize << std::min<size_t>(pool.blocks.size(), 3), kLargestBlockSize);
    // Whatever can throw comes before the memory, so that none leaks.
    pool.blocks.reserve(pool.blocks.size() + 1);
    auto block = std::make_unique<MemoryBlock>(MemoryBlock{VK_NULL_HANDLE, nullptr, poolIndex, RangeAllocator(size)});
    block->memory = allocateMemory(type, size, &block->mapped);
    pool.blocks.push_back(std::move(block));
    return *pool.blocks.back();
}

void MemoryAllocator::free(const MemoryAllocation& allocation) {
    if (!allocation.memory) return;
    std::lock_guard lock(mutex_);
    if (!allocation.block) {
        vkFreeMemory(device_, allocation.memory, nullptr);  // also unmaps
        --dedicated_;
        return;
    }
    MemoryBlock* block = allocation.block;
    block->ranges.free(allocation.offset, allocation.size);
    usedBytes_ -= allocation.size;
    if (!block->ranges.empty()) return;
    // One empty block stays, so that a small resource made and destroyed
    // again and again does not allocate every time.
    std::vector<std::unique_ptr<MemoryBlock>>& blocks = pools_[block->pool].blocks;
    const bool anotherSpare = std::any_of(blocks.begin(), blocks.end(), [&](const std::unique_ptr<MemoryBlock>& b) {
        return b.get() != block && b->ranges.empty();
    });
    if (!anotherSpare) return;
    vkFreeMemory(device_, block->memory, nullptr);
    blocks.erase(std::find_if(blocks.begin(), blocks.end(),
                              [&](const std::unique_ptr<MemoryBlock>& b) { return b.get() == block; }));
}

MemoryUse MemoryAllocator::use() const {
    std::lock_guard lock(mutex_);
    MemoryUse use;
    use.dedicated = dedicated_;
    use.usedBytes = usedBytes_;
    for (const Pool& pool : pools_)
        for (const std::unique_ptr<MemoryBlock>& block : pool.blocks) {
            ++use.blocks;
            use.blockBytes += block->ranges.size();
        }
    return use;
}

}  // namespace engine
