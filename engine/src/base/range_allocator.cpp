#include "base/range_allocator.h"

#include <iterator>

namespace engine {

RangeAllocator::RangeAllocator(uint64_t size) : size_(size), freeBytes_(size) {
    if (size > 0) free_.emplace(0, size);
}

std::optional<uint64_t> RangeAllocator::allocate(uint64_t size, uint64_t alignment) {
    if (size == 0) return std::nullopt;
    if (alignment == 0) alignment = 1;
    for (auto it = free_.begin(); it != free_.end(); ++it) {
        const uint64_t begin = it->first;
        const uint64_t end = begin + it->second;
        const uint64_t aligned = (begin + alignment - 1) / alignment * alignment;
        if (aligned >= end || end - aligned < size) continue;
        free_.erase(it);
        if (aligned > begin) free_.emplace(begin, aligned - begin);
        if (aligned + size < end) free_.emplace(aligned + size, end - aligned - size);
        freeBytes_ -= size;
        return aligned;
    }
    return std::nullopt;
}

void RangeAllocator::free(uint64_t offset, uint64_t size) {
    uint64_t begin = offset;
    uint64_t end = offset + size;
    auto next = free_.lower_bound(offset);
    if (next != free_.begin()) {
        auto previous = std::prev(next);
        if (previous->first + previous->second == begin) {
            begin = previous->first;
            free_.erase(previous);
        }
    }
    if (next != free_.end() && next->first == end) {
        end += next->second;
        free_.erase(next);
    }
    free_.emplace(begin, end - begin);
    freeBytes_ += size;
}

}  // namespace engine
