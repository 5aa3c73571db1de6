#pragma once
// The C interface of libreflect_oiio, the module through which the engine
// reads and writes the image formats it has no codec of its own for (EXR,
// Radiance HDR, TIFF, ...). OpenImageIO loads some 260 libraries, which
// cost every process 0.4 s and 130 MiB before main(); behind dlopen, only a
// process that opens such a file pays that.

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// Where the pixels go once the size is known: width x height x 4 channels of
// 8-bit or (where `isFloat`) 32-bit float values, rows top to bottom; null
// refuses the image, and the caller keeps its own reason.
typedef void* (*ReflectImageAllocate)(void* context, uint32_t width, uint32_t height, int isFloat);

typedef struct ReflectImageModule {
    // Reads the first subimage of `path`: float files as float where
    // `floatIfLinear`, else 8-bit. Grey fills RGB; missing alpha is opaque.
    // Returns 0 on success, else writes a one-line reason into `error`.
    int (*read)(const char* path, int floatIfLinear, void* context, ReflectImageAllocate allocate, char* error,
                size_t errorSize);
    // Whether `write` knows the format of this path's extension.
    int (*canWrite)(const char* path);
    // Writes 8-bit RGBA pixels as `channels` (3 or 4) channels to `path`.
    int (*write)(const char* path, uint32_t width, uint32_t height, int channels, const uint8_t* rgba, char* error,
                 size_t errorSize);
    // As `read`, from `size` bytes in memory of the format `extension`
    // names ("webp"), always 8-bit.
    int (*readMemory)(const uint8_t* bytes, size_t size, const char* extension, void* context,
                      ReflectImageAllocate allocate, char* error, size_t errorSize);
} ReflectImageModule;

// The module's one symbol; the version is in its name.
#define REFLECT_IMAGE_MODULE_ENTRY "reflect_image_module_v2"
const ReflectImageModule* reflect_image_module_v2(void);

#ifdef __cplusplus
}
#endif
