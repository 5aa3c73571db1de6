#pragma once
// The C interface of libreflect_draco, the module through which the loader
// decodes KHR_draco_mesh_compression data with Debian's libdraco. Behind
// dlopen for two reasons: libdraco carries copies of stb and of a tinygltf
// of another version, which linked into a program would stand in for
// libtinygltf's (another layout: a crash at the first load); and only a
// process that opens a Draco file pays for the library.

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ReflectDracoMesh ReflectDracoMesh;

typedef struct ReflectDracoModule {
    // Decodes a Draco triangle mesh; null on failure, with a one-line reason
    // in `error`.
    ReflectDracoMesh* (*decode)(const uint8_t* bytes, size_t size, char* error, size_t errorSize);
    uint32_t (*pointCount)(const ReflectDracoMesh* mesh);
    uint32_t (*faceCount)(const ReflectDracoMesh* mesh);
    // The faces' point indices, 3 per face, into `out`.
    void (*indices)(const ReflectDracoMesh* mesh, uint32_t* out);
    // The attribute of unique id `id` for every point, converted to
    // `components` values of glTF component type `componentType` (5120 to
    // 5126) each, one element every `stride` bytes of `out`. Returns 0 on
    // success, 1 when the mesh has no such attribute, 2 when its values
    // cannot be converted.
    int (*attribute)(const ReflectDracoMesh* mesh, uint32_t id, int componentType, int components, uint8_t* out,
                     size_t stride);
    void (*release)(ReflectDracoMesh* mesh);
} ReflectDracoModule;

// The module's one symbol; the version is in its name.
#define REFLECT_DRACO_MODULE_ENTRY "reflect_draco_module_v1"
const ReflectDracoModule* reflect_draco_module_v1(void);

#ifdef __cplusplus
}
#endif
