// FXAA's edge list, which fxaa_edges.comp writes and fxaa_filter.comp reads
// (shader_interface.h describes it).
#ifndef FXAA_EDGE_LIST_GLSL
#define FXAA_EDGE_LIST_GLSL

#include "shader_interface.h"

layout(set = kPostSet, binding = kPostEdgesBinding, std430) buffer EdgeList {
    FxaaEdgeListHeader header;
    uint pixels[];
};

#endif
