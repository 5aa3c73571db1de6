#pragma once
// The mip levels of a cube map, which rough surfaces read: level L stands
// for roughness (L - log2(size) + 8) / 8 (shaders/include/environment.glsl),
// so that a surface looks the same in a cube of any size.
// - Box: each level the 2x2 average of the one above it, face by face; cheap,
//   but its blur neither has the GGX lobe's shape nor crosses face edges.
// - Ggx: each level the environment convolved with the GGX lobe of its
//   roughness, the split-sum approximation's prefiltered radiance (Karis
//   2013: the normal, the view and the reflected direction taken as one),
//   importance-sampled, each sample read from the box chain at the level its
//   solid angle covers (filtered importance sampling, Krivanek and Colbert
//   2008), so that 16 to 64 samples a texel (the rougher, the more) do not
//   alias.

#include <array>
#include <cstdint>
#include <vector>

#include "reflect/environment/environment_map.h"
#include "reflect/scene/render_settings.h"

namespace engine {

// levels[l][face]: size >> l texels on a side, rows top to bottom; level 0 is the cube's own.
struct CubeLevels {
    uint32_t size = 0;
    std::vector<std::array<std::vector<glm::vec4>, 6>> levels;
};

CubeLevels filteredLevels(const CubeFaces& cube, MipFilter filter);

// The roughness level `level` of a cube of `size` stands for, 0 to 1: at or
// below 0 the level is a mirror's, and the box chain's is as sharp as it gets.
float mipLevelRoughness(uint32_t level, uint32_t size);
// The samples a GGX level of this roughness takes per texel: a narrow lobe
// needs few, each read from a sharp level (at 0.125, the first level of a
// 256 cube, the lobe is little more than a texel wide).
uint32_t prefilterSamples(float roughness);
// mipLevelRoughness's inverse: the (fractional) level a surface of `roughness` reads, before
// it is clamped to the chain; trilinear filtering reads the two around it.
float mipLevelFor(float roughness, uint32_t size);
// How far into a face, in texels of GGX level `level` of a cube of `size`,
// the level's texels can read the face across an edge: the widest angle a
// sample strays from its texel, plus half a texel of the coarsest level it
// reads (bilinear filtering crosses an edge within half a texel of it),
// scaled by the most a face's plane stretches an angle (3, at its corners).
// Beyond it a texel depends on its own face's box chain alone, so that after
// a capture of some faces only they and strips this wide of the faces around
// them need filtering again. At least 1; `size >> level` where it spans the
// face, and then may reach further, into the opposite face too.
uint32_t prefilterReach(uint32_t level, uint32_t size);

// Bilinear within the face a direction selects (Vulkan's face selection),
// clamped at its edges; `faces` are `size` texels on a side.
glm::vec3 sampleCubeFaces(const std::array<std::vector<glm::vec4>, 6>& faces, uint32_t size,
                          const glm::vec3& direction);

}  // namespace engine
