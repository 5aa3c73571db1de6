#version 460
// One mip level of a sphere or dual-paraboloid map (environment_maps.glsl),
// every layer, resampled from a cube map at the level whose texels are as
// large, so that its levels blur as the cube's do (GGX-prefiltered or box).
#extension GL_GOOGLE_include_directive : require
#include "environment_maps.glsl"
#include "shader_interface.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = kLevelSourceBinding) uniform samplerCube cube;
layout(set = 0, binding = kLevelTargetBinding, rgba16f) uniform writeonly image2DArray level;

layout(push_constant, std430) uniform ResampleBlock {
    ResampleConstants pass;
};

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= uint(pass.size) || id.y >= uint(pass.size)) return;
    vec2 p = (vec2(id.xy) + 0.5) / float(pass.size) * 2.0 - 1.0;
    vec3 inFrame = environmentMapDirection(pass.kind, p, int(id.z));
    // The frame's inverse is its transpose: a rotation.
    vec3 world = transpose(mat3(pass.environmentFrame)) * inFrame;
    float lastLevel = float(textureQueryLevels(cube) - 1);
    imageStore(level, ivec3(id), vec4(textureLod(cube, world, clamp(pass.sourceLod, 0.0, lastLevel)).rgb, 1.0));
}
