#pragma once
// The byte ranges of one memory block: which are free, where an aligned
// request fits, and how freed ranges merge with their free neighbours so that
// the block does not splinter. Pure bookkeeping (no Vulkan), so that the
// device-memory sub-allocator's arithmetic is tested on the CPU.

#include <cstdint>
#include <map>
#include <optional>

namespace engine {

class RangeAllocator {
public:
    explicit RangeAllocator(uint64_t size);

    // The offset of `size` bytes starting at a multiple of `alignment`, at the
    // lowest such place (first fit); none when no free range holds them. The
    // padding an alignment skips stays free.
    std::optional<uint64_t> allocate(uint64_t size, uint64_t alignment);
    // Returns a range allocate() gave, with the size asked for then.
    void free(uint64_t offset, uint64_t size);

    uint64_t size() const { return size_; }
    uint64_t freeBytes() const { return freeBytes_; }
    bool empty() const { return freeBytes_ == size_; }  // nothing allocated
    size_t freeRangeCount() const { return free_.size(); }

private:
    uint64_t size_;
    uint64_t freeBytes_;
    std::map<uint64_t, uint64_t> free_;  // offset -> size, never two adjacent
};

}  // namespace engine
