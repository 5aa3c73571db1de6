// libreflect_draco: the module_interface.h functions, through libdraco.

#include <cstdio>
#include <cstring>
#include <memory>

#include <draco/compression/decode.h>

#include "load/draco_module/module_interface.h"

struct ReflectDracoMesh {
    std::unique_ptr<draco::Mesh> mesh;
};

namespace {

ReflectDracoMesh* decode(const uint8_t* bytes, size_t size, char* error, size_t errorSize) try {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes), size);
    auto result = draco::Decoder().DecodeMeshFromBuffer(&buffer);
    if (!result.ok()) {
        std::snprintf(error, errorSize, "%s", result.status().error_msg());
        return nullptr;
    }
    return new ReflectDracoMesh{std::move(result).value()};
} catch (...) {  // nothing may unwind into the caller's C interface
    std::snprintf(error, errorSize, "out of memory or an internal error of libdraco");
    return nullptr;
}

uint32_t pointCount(const ReflectDracoMesh* mesh) { return mesh->mesh->num_points(); }

uint32_t faceCount(const ReflectDracoMesh* mesh) { return mesh->mesh->num_faces(); }

void indices(const ReflectDracoMesh* mesh, uint32_t* out) {
    for (draco::FaceIndex f(0); f < mesh->mesh->num_faces(); ++f)
        for (int corner = 0; corner < 3; ++corner) *out++ = mesh->mesh->face(f)[corner].value();
}

template <typename T>
bool convert(const draco::PointAttribute& attribute, uint32_t points, int components, uint8_t* out, size_t stride) {
    T value[4] = {};
    for (uint32_t p = 0; p < points; ++p) {
        const draco::AttributeValueIndex index = attribute.mapped_index(draco::PointIndex(p));
        if (index.value() >= attribute.size() ||
            !attribute.ConvertValue<T>(index, static_cast<int8_t>(components), value))
            return false;
        std::memcpy(out + size_t{p} * stride, value, sizeof(T) * static_cast<size_t>(components));
    }
    return true;
}

int attribute(const ReflectDracoMesh* mesh, uint32_t id, int componentType, int components, uint8_t* out,
              size_t stride) {
    const draco::PointAttribute* attribute = mesh->mesh->GetAttributeByUniqueId(id);
    if (!attribute) return 1;
    if (components < 1 || components > 4) return 2;
    const uint32_t points = mesh->mesh->num_points();
    bool converted = false;
    switch (componentType) {
        case 5120: converted = convert<int8_t>(*attribute, points, components, out, stride); break;
        case 5121: converted = convert<uint8_t>(*attribute, points, components, out, stride); break;
        case 5122: converted = convert<int16_t>(*attribute, points, components, out, stride); break;
        case 5123: converted = convert<uint16_t>(*attribute, points, components, out, stride); break;
        case 5125: converted = convert<uint32_t>(*attribute, points, components, out, stride); break;
        case 5126: converted = convert<float>(*attribute, points, components, out, stride); break;
        default: break;
    }
    return converted ? 0 : 2;
}

void release(ReflectDracoMesh* mesh) { delete mesh; }

constexpr ReflectDracoModule kModule{decode, pointCount, faceCount, indices, attribute, release};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ReflectDracoModule* reflect_draco_module_v1(void) {
    return &kModule;
}
