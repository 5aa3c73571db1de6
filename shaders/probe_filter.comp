#version 460
// One mip level of a probe's GGX-prefiltered cube (the faces' texels that read
// what a capture changed: ProbeFilterConstants::edges), read from
// the probe's box-filtered chain: engine/src/environment/cube_filter.cpp's
// filter, on the GPU, so that live probes' rough reflections have the lobe's
// shape and cross face edges as the static environment's do.
#extension GL_GOOGLE_include_directive : require
#include "shader_interface.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = kLevelSourceBinding) uniform samplerCube boxChain;
layout(set = 0, binding = kLevelTargetBinding, rgba16f) uniform writeonly image2DArray level;

layout(push_constant, std430) uniform FilterBlock {
    ProbeFilterConstants pass;
};

const float PI = 3.14159265358979;

// environment_map.cpp's cubeDirection: Vulkan's face selection, inverted.
vec3 cubeDirection(uint face, vec2 st) {
    vec2 uv = 2.0 * st - 1.0;
    if (face == 0u) return vec3(1.0, -uv.y, -uv.x);
    if (face == 1u) return vec3(-1.0, -uv.y, uv.x);
    if (face == 2u) return vec3(uv.x, 1.0, uv.y);
    if (face == 3u) return vec3(uv.x, -1.0, -uv.y);
    if (face == 4u) return vec3(uv.x, -uv.y, 1.0);
    return vec3(-uv.x, -uv.y, -1.0);
}

// base/lobe_sampling.h's basisAround and radicalInverse.
mat3 basisAround(vec3 n) {
    float s = (floatBitsToUint(n.z) & 0x80000000u) != 0u ? -1.0 : 1.0;  // copysign(1, n.z), -0 included
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return mat3(vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x), vec3(b, s + n.y * n.y * a, -n.y), n);
}

float radicalInverse(uint bits) { return float(bitfieldReverse(bits)) * 2.3283064365386963e-10; }

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= uint(pass.size) || id.y >= uint(pass.size)) return;
    int x = int(id.x), y = int(id.y), side = pass.size, e = int(id.z) * 4;
    if (x >= pass.edges[e] && x < side - pass.edges[e + 1] && y >= pass.edges[e + 2] &&
        y < side - pass.edges[e + 3])
        return;
    vec3 n = normalize(cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(pass.size)));
    vec3 result;
    if (pass.roughness <= 0.0) {
        // A mirror's level: the box chain's own, read at its texel centre.
        result = textureLod(boxChain, n, float(pass.level)).rgb;
    } else {
        float alpha = pass.roughness * pass.roughness, a2 = alpha * alpha;
        uint samples = uint(pass.samples);
        float texelSolidAngle = 4.0 * PI / (6.0 * float(pass.sourceSize) * float(pass.sourceSize));
        float lastLevel = float(textureQueryLevels(boxChain) - 1);
        mat3 basis = basisAround(n);
        vec3 sum = vec3(0.0);
        float weight = 0.0;
        for (uint i = 0u; i < samples; ++i) {
            float u1 = (float(i) + 0.5) / float(samples), u2 = radicalInverse(i);
            float cosTheta = sqrt((1.0 - u2) / (1.0 + (a2 - 1.0) * u2));
            float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
            float phi = 2.0 * PI * u1;
            vec3 h = basis * vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
            vec3 l = 2.0 * cosTheta * h - n;  // v = n
            float nDotL = dot(n, l);
            if (nDotL <= 0.0) continue;
            // pdf(l) = D(h) (n.h) / (4 v.h) = D / 4 with v = n.
            float d = cosTheta * cosTheta * (a2 - 1.0) + 1.0;
            float pdf = a2 / (PI * d * d) / 4.0;
            float lod = 0.5 * log2(1.0 / (float(samples) * pdf) / texelSolidAngle);
            sum += textureLod(boxChain, l, clamp(lod, 0.0, lastLevel)).rgb * nDotL;
            weight += nDotL;
        }
        result = weight > 0.0 ? sum / weight : textureLod(boxChain, n, 0.0).rgb;
    }
    imageStore(level, ivec3(id), vec4(result, 1.0));
}
