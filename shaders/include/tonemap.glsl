// Display transforms from scene-linear radiance to display-linear [0,1]; the
// sRGB attachment does the final encoding.
#ifndef TONEMAP_GLSL
#define TONEMAP_GLSL

#include "shader_interface.h"

// Khronos PBR Neutral: keeps base colours faithful up to 0.76, then
// compresses highlights toward white.
vec3 tonemapNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

// ACES filmic curve, Narkowicz's fit.
vec3 tonemapAces(vec3 x) {
    x *= 0.6;
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Probe faces are RGBA16F: radiance beyond half float's largest value
// would become infinite (and then NaN in tone mapping), so it is scaled down
// as a whole, which keeps its hue; NaN becomes black.
vec3 captureRadiance(vec3 color) {
    color = mix(color, vec3(0.0), isnan(color));
    float peak = max(color.r, max(color.g, color.b));
    return peak > 65504.0 ? color * (65504.0 / peak) : color;
}

vec3 displayTransform(vec3 color, float exposure, int mode) {
    color *= exposure;
    if (mode == kTonemapCapture) return captureRadiance(color);
    if (mode == kTonemapNeutral) color = tonemapNeutral(color);
    else if (mode == kTonemapAces) color = tonemapAces(color);
    return clamp(color, 0.0, 1.0);
}

#endif
