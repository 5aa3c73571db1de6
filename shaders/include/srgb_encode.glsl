// The sRGB transfer function, for post passes that write the display's
// encoded values themselves (through a UNORM view) rather than let an sRGB
// attachment encode them.
#ifndef SRGB_ENCODE_GLSL
#define SRGB_ENCODE_GLSL

vec3 srgbEncode(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

#endif
