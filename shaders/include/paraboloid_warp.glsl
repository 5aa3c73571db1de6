// The direct capture of a paraboloid hemisphere (environment_maps.glsl's
// layer 0, in the frame of FrameUniforms::view): each vertex is moved to
// where its direction from the probe lies in the map, p = d.xy / (1 + d.z),
// and the rasteriser joins the vertices with straight lines. The map bends
// every straight edge into an arc, so a triangle is right at its vertices
// only; one that spans a large angle is drawn as the wrong shape.
#ifndef PARABOLOID_WARP_GLSL
#define PARABOLOID_WARP_GLSL

// Beyond the hemisphere, down to d.z = -0.4 (p up to 1.53 from the centre),
// so that the square map's corners (d.z = -1/3) are drawn too: filtering at
// the rim blends what lies just past it.
const float kParaboloidBeyondRim = 0.4;

// The clip-space position of a point at `viewPosition` in the hemisphere's
// frame, and its clip distance (negative: cut away). Depth is near / distance,
// reversed like the perspective passes' (1 at the near distance).
vec4 paraboloidPosition(vec3 viewPosition, float near, out float clipDistance) {
    float distance = max(length(viewPosition), 1e-30);
    vec3 d = viewPosition / distance;
    clipDistance = d.z + kParaboloidBeyondRim;
    // Points cut away may still be vertices of a triangle that is kept:
    // they must stay finite.
    return vec4(d.xy / max(1.0 + d.z, 1e-3), near / distance, 1.0);
}

#endif
