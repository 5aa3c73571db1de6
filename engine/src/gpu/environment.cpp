#include "gpu/environment.h"

#include <cmath>

namespace engine {

glm::vec3 skyRadiance(const SkyGradient& sky, const glm::vec3& d) {
    float y = glm::clamp(d.y, -1.0f, 1.0f);
    glm::vec3 c = y >= 0.0f ? glm::mix(sky.horizon, sky.zenith, std::sqrt(y))
                            : glm::mix(sky.horizon, sky.ground, std::sqrt(-y));
    return c * sky.intensity;
}

std::array<glm::vec3, 9> irradianceCoefficients(const SkyGradient& sky) {
    // Project the radiance onto the real SH basis by numerical integration
    // over a latitude-longitude grid, then apply the cosine lobe's
    // convolution weights (Ramamoorthi and Hanrahan 2001).
    constexpr int kTheta = 64, kPhi = 128;
    constexpr double kPi = 3.14159265358979323846;
    // Normalisation constants K of each basis polynomial.
    constexpr double k[9] = {0.282095, 0.488603, 0.488603, 0.488603, 1.092548, 1.092548, 0.315392, 1.092548, 0.546274};
    // Cosine-lobe weights A_l / pi for bands 0, 1, 2.
    constexpr double a[9] = {1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25};
    std::array<glm::dvec3, 9> sum{};
    for (int i = 0; i < kTheta; ++i) {
        double theta = (i + 0.5) * kPi / kTheta;
        double weight = std::sin(theta) * (kPi / kTheta) * (2.0 * kPi / kPhi);
        for (int j = 0; j < kPhi; ++j) {
            double phi = (j + 0.5) * 2.0 * kPi / kPhi;
            double x = std::sin(theta) * std::cos(phi), y = std::cos(theta), z = std::sin(theta) * std::sin(phi);
            glm::dvec3 radiance = glm::dvec3(skyRadiance(sky, glm::vec3(x, y, z))) * weight;
            const double basis[9] = {1.0, y, z, x, x * y, y * z, 3.0 * z * z - 1.0, x * z, x * x - y * y};
            for (int b = 0; b < 9; ++b) sum[b] += radiance * basis[b];
        }
    }
    std::array<glm::vec3, 9> result;
    for (int b = 0; b < 9; ++b) result[b] = glm::vec3(sum[b] * (a[b] * k[b] * k[b]));
    return result;
}

}  // namespace engine
