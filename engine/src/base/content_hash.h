#pragma once
// A 64-bit FNV-1a hash of values' bytes: a key that changes when what went
// into it changes (a collision, at odds of 2^-64 per comparison, would keep
// one probe face's old capture for a frame).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace engine {

class ContentHash {
public:
    // Trivially copyable values only, with no padding left unset: every
    // byte counts.
    template <typename T>
    void add(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        for (unsigned char byte : bytes) hash_ = (hash_ ^ byte) * 0x100000001b3ull;
    }
    uint64_t value() const { return hash_; }

private:
    uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace engine
