#pragma once
// The benchmark's generated scenes, built in memory as the loader would
// leave them (world transforms, instances, bounds, tangents).

#include "reflect/scene/scene.h"

// A torus knot of 100,000 triangles with a textured, normal-mapped,
// rough material (so no probe), under one directional light.
engine::Scene torusKnotScene();

// Sixteen mirror spheres (metallic 1, roughness 0.05: each gets a probe) in
// a 4 x 4 grid on a textured floor, under one directional light.
engine::Scene mirrorSpheresScene();

// The walker scene (scenes/walker) with its character eight times as finely
// tessellated: 150,000 skinned triangles walking round a chrome ball.
engine::Scene denseWalkerScene();
