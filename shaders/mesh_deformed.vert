#version 460
#extension GL_GOOGLE_include_directive : require
#define DEFORMED_VERTICES
#include "mesh_vertex.glsl"
