#pragma once
// C++ mirrors of the structs the shaders read (shaders/include/*.glsl), in
// std140/std430 layout. Each size is asserted so that a change on one side
// without the other fails to compile.

#include <cstdint>

#include <glm/glm.hpp>

namespace engine::gpu {

constexpr uint32_t kMaxLights = 8;  // MAX_LIGHTS in shaders/include/frame.glsl

enum LightType : int32_t { kLightDirectional = 0, kLightPoint = 1, kLightSpot = 2 };
enum FrameFlags : int32_t { kFlagNormalMaps = 1 };
constexpr int32_t kTonemapCapture = 3;  // TONEMAP_CAPTURE: probe faces keep scene-linear radiance
enum TextureSlot : uint32_t {
    kTexBaseColor = 0,
    kTexMetallicRoughness = 1,
    kTexNormal = 2,
    kTexOcclusion = 3,
    kTexEmissive = 4,
    kTextureSlots = 5
};

struct Light {
    glm::vec4 position;   // xyz, w type
    glm::vec4 direction;  // xyz travel direction, w range
    glm::vec4 color;      // rgb colour * intensity
    glm::vec4 spot;       // x angle scale, y angle offset
};
static_assert(sizeof(Light) == 64);

struct FrameUniforms {
    glm::mat4 view;
    glm::mat4 projection;
    glm::mat4 viewProjection;
    glm::mat4 inverseViewProjection;
    glm::vec4 cameraPosition;
    glm::vec4 cameraForward;
    glm::vec4 irradianceSH[9];
    glm::vec4 params;
    glm::ivec4 modes;
    Light lights[kMaxLights];
};
static_assert(sizeof(FrameUniforms) == 4 * 64 + 2 * 16 + 9 * 16 + 2 * 16 + kMaxLights * 64);

struct MaterialUniforms {
    glm::vec4 baseColorFactor;
    glm::vec4 emissive;
    glm::vec4 factors;
    glm::ivec4 modes;
    glm::ivec4 texCoords;
    glm::ivec4 texCoords2;
    glm::vec4 uvTransform[2 * kTextureSlots];
};
static_assert(sizeof(MaterialUniforms) == 6 * 16 + 10 * 16);

struct DrawConstants {
    glm::mat4 model;
    glm::vec4 normalColumns[3];  // normalColumns[0].w holds the sign of the model matrix's determinant
    glm::vec4 environment;       // x: factor on the bound environment map
};
static_assert(sizeof(DrawConstants) == 128);

}  // namespace engine::gpu
