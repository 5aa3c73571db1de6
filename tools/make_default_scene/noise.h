#pragma once
// Integer-hash noise. Everything here is a pure function of its arguments, so
// the textures come out bit-identical on every run, and every function tiles
// over uv in [0,1) so repeating samplers show no seams.

#include <cstdint>

#include <glm/glm.hpp>

namespace scenegen {

// A well-mixed 32-bit hash of (x, y, seed).
uint32_t hash2(int32_t x, int32_t y, uint32_t seed);

// hash2 mapped to [0, 1).
float hashUnit(int32_t x, int32_t y, uint32_t seed);

// Smoothly interpolated lattice noise in [0, 1) over uv in [0,1)^2, with
// `cells` lattice cells across the unit square; wraps at the square's edges.
float tiledValueNoise(const glm::vec2& uv, int cells, uint32_t seed);

// Sum of `octaves` tiledValueNoise layers, each with twice the cells and half
// the weight of the last, renormalised to [0, 1).
float tiledFbm(const glm::vec2& uv, int cells, int octaves, uint32_t seed);

}  // namespace scenegen
