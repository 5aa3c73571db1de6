// Per-frame data shared by every pass; mirrored by engine/src/gpu/gpu_types.h.
#ifndef FRAME_GLSL
#define FRAME_GLSL

#define MAX_LIGHTS 8  // each carries a tangent-space vector from vertex to fragment shader
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

#define TONEMAP_NONE 0
#define TONEMAP_NEUTRAL 1
#define TONEMAP_ACES 2
#define TONEMAP_CAPTURE 3  // probe faces: scene-linear radiance, unclamped, for an HDR target

#define FLAG_NORMAL_MAPS 1

struct Light {
    vec4 position;   // xyz world position, w type
    vec4 direction;  // xyz direction the light travels (unit), w range (0: infinite)
    vec4 color;      // rgb colour * intensity
    vec4 spot;       // x angle scale, y angle offset (KHR_lights_punctual's smooth cone)
};

layout(set = 0, binding = 0, std140) uniform FrameUniforms {
    mat4 view;
    mat4 projection;
    mat4 viewProjection;
    mat4 inverseViewProjection;
    vec4 cameraPosition;  // xyz eye; w 1 for perspective, 0 for orthographic
    vec4 cameraForward;   // xyz direction the orthographic camera looks along
    vec4 irradianceSH[9]; // L2 spherical harmonics of the environment's irradiance / pi
    vec4 params;          // x exposure multiplier, y factor on the irradiance (0: environment off)
    ivec4 modes;          // x light count, y tone mapping, z debug view, w flags
    Light lights[MAX_LIGHTS];
} frame;

#endif
