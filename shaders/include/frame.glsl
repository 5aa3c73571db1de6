// Per-pass data shared by every draw of a pass (set 0).
#ifndef FRAME_GLSL
#define FRAME_GLSL

#include "shader_interface.h"

layout(set = kFrameSet, binding = kFrameBinding, std140) uniform FrameBlock {
    FrameUniforms frame;
};

#endif
