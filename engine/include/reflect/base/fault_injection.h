#pragma once
// Failures injected for the tests, named by the environment variable
// REFLECT_INJECT_FAULT (unset in normal runs, where every check is false):
//   device-memory:N  the N-th device-memory allocation fails, out of device memory
//   image-decode     every image fails to decode
//   write-full       writing an output image fails part-way, as on a full disk
//   surface-lost:N   the viewer's N-th swapchain acquire finds its window's surface lost

namespace engine {

enum class Fault { DeviceMemory, ImageDecode, WriteFull, SurfaceLost };

// Whether this call at `fault`'s site fails (each call counts).
bool faultInjected(Fault fault);

}  // namespace engine
