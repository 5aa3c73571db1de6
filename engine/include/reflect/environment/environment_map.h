#pragma once
// Static environments as cube maps: built on the CPU from an equirectangular
// panorama or from the sky gradient, with a mip chain that rough surfaces
// sample, and the diffuse irradiance as spherical harmonics.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reflect/image/image_io.h"
#include "reflect/scene/render_settings.h"
#include "reflect/scene/scene.h"

namespace engine {

// Vulkan's cube-map convention (the specification's "Cube map face
// selection" table): faces +X, -X, +Y, -Y, +Z, -Z; on each face s runs
// right and t runs down the stored image. direction(face, s, t) is the
// (unnormalised) direction whose lookup lands there.
glm::vec3 cubeDirection(int face, float s, float t);
// Its inverse, Vulkan's face selection: the face a lookup along `direction`
// reads and where on it (s and t not finite for a zero direction).
struct CubeFacePoint {
    int face;
    float s, t;
};
CubeFacePoint cubeFacePoint(const glm::vec3& direction);

// How a probe's camera looks at each face: along `direction`, with `up`
// toward growing t. With cubeFaceProjection, pixel (x, y) of a face rendered
// from this view sees cubeDirection(face, (x + 0.5) / n, (y + 0.5) / n).
struct CubeFaceBasis {
    glm::vec3 direction;
    glm::vec3 up;
};
CubeFaceBasis cubeFaceBasis(int face);
glm::mat4 cubeFaceView(int face, const glm::vec3& centre);
// Square, 90 degrees, reversed depth with an infinite far plane; unlike
// View's projections it does not flip y (view-space up lands on growing
// framebuffer y, as the face table wants), so the image is mirrored and
// front faces wind the other way round.
glm::mat4 cubeFaceProjection(float znear);

// The panorama convention: longitude along x with the image centre looking
// toward -Z and +X a quarter turn to the right of it; latitude along y with
// the top row looking straight up (+Y).
glm::vec2 panoramaUv(const glm::vec3& direction);

struct CubeFaces {
    uint32_t size = 0;  // a power of two, so that every mip level halves exactly
    std::array<std::vector<glm::vec4>, 6> levels0;  // linear radiance, size x size per face, rows top to bottom
};

// Bilinear samples of an equirectangular panorama of linear radiance.
CubeFaces cubeFromPanorama(const RadianceImage& panorama, uint32_t size);
// An 8-bit sRGB image (a scene's, or a test's) as linear radiance.
RadianceImage radianceFromSrgb(const Image& image);
CubeFaces cubeFromSky(const SkyGradient& sky, uint32_t size);

// Coefficients of the basis {1, y, z, x, xy, yz, 3z^2-1, xz, x^2-y^2} (the
// order of shaders/include/environment.glsl) whose sum is the
// cosine-convolved radiance divided by pi.
std::array<glm::vec3, 9> irradianceCoefficients(const CubeFaces& cube);

}  // namespace engine
