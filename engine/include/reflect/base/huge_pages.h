#pragma once
// Large buffers touched for the first time cost a page fault per 4 KiB, which
// on virtual machines dominates loading and uploading big textures. Asking
// the kernel for transparent huge pages (2 MiB) before the first touch cuts
// those faults by a factor of 512 where the kernel allows it ("madvise" or
// "always" in /sys/kernel/mm/transparent_hugepage/enabled).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace engine {

// A hint for the 2 MiB-aligned part of [data, data + size); harmless when
// refused or when the memory is not anonymous.
void adviseHugePages(void* data, size_t size);

// Resizes an empty vector to `size` zero bytes, with the hint given before
// the zeroing touches the pages.
void resizeWithHugePages(std::vector<uint8_t>& bytes, size_t size);

}  // namespace engine
