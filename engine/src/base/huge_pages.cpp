#include "reflect/base/huge_pages.h"

#include <sys/mman.h>

namespace engine {

void adviseHugePages(void* data, size_t size) {
    constexpr uintptr_t kHugePage = uintptr_t(2) << 20;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + size) & ~(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void resizeWithHugePages(std::vector<uint8_t>& bytes, size_t size) {
    bytes.reserve(size);  // allocates without touching
    adviseHugePages(bytes.data(), size);
    bytes.resize(size);
}

}  // namespace engine
