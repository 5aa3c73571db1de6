#pragma once
// Memory the process has freed goes back to the system. glibc keeps freed
// heap memory for reuse, and on lavapipe device memory is heap memory too, so
// that what a scene's loading or upload freed (decoders' buffers, decoded
// pixels, staging) would otherwise stay resident for the rest of the run.

namespace engine {

// Releases the free pages of every malloc arena (malloc_trim); a no-op
// where the C library has no such call.
void returnFreedMemory();

}  // namespace engine
