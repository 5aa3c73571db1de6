// The split-sum table the shaders and the ray tracer read: the GGX lobe's
// reflected energy as a quadrature finds it head on, and Schlick's Fresnel
// where the lobe is a mirror.

#include <cmath>

#include <gtest/gtest.h>

#include "reflect/environment/split_sum_table.h"

namespace {

// The lobe's albedo with Fresnel 1 seen head on (v = n): the integral over
// the hemisphere of D(h) G2(l, v) / 4, with the height-correlated G2.
double albedoHeadOn(double alpha) {
    const double pi = 3.14159265358979, a2 = alpha * alpha;
    const int steps = 20000;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) / steps * 0.5 * pi;
        const double nDotL = std::cos(theta), nDotH = std::cos(theta / 2.0);
        const double d = nDotH * nDotH * (a2 - 1.0) + 1.0;
        const double v = 0.5 / (nDotL + std::sqrt(nDotL * nDotL * (1.0 - a2) + a2));
        sum += a2 / (pi * d * d) * nDotL * v * std::sin(theta) * (0.5 * pi / steps) * 2.0 * pi;
    }
    return sum;
}

TEST(SplitSumTable, HeadOnItHoldsTheLobesAlbedo) {
    // The table's last column is n.v = 31/32: near enough head on.
    for (float roughness : {0.3f, 0.5f, 0.8f}) {
        const glm::vec2 ab = engine::splitSumLookup(1.0f, roughness);
        EXPECT_NEAR(ab.x + ab.y, albedoHeadOn(double(roughness) * roughness), 0.015) << "roughness " << roughness;
        EXPECT_LT(ab.y, 0.01f) << "head on, Schlick's Fresnel adds next to nothing to f0";
    }
}

TEST(SplitSumTable, AMirrorReflectsSchlicksFresnel) {
    // Roughness near 0: the lobe is the reflected ray, all of it kept, split
    // as Schlick's f0 + (1 - f0)(1 - n.v)^5.
    for (float nDotV : {0.3f, 0.6f, 0.9f}) {
        const glm::vec2 ab = engine::splitSumLookup(nDotV, 0.0f);
        EXPECT_NEAR(ab.x + ab.y, 1.0f, 0.02f) << "n.v " << nDotV;
        EXPECT_NEAR(ab.y, std::pow(1.0f - nDotV, 5.0f), 0.02f) << "n.v " << nDotV;
    }
}

}  // namespace
