#include "reflect/environment/split_sum_table.h"

#include <algorithm>
#include <cmath>

#include "base/lobe_sampling.h"

namespace engine {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr uint32_t kSamples = 2048;

// A and B by importance-sampling the GGX distribution of half vectors: the
// lobe's V * 4 n.l v.h / n.h, split by Schlick's (1 - Fc) f0 + Fc f90.
glm::vec2 integrate(float nDotV, float roughness) {
    const float alpha = roughness * roughness, a2 = alpha * alpha;
    const glm::vec3 v(std::sqrt(1.0f - nDotV * nDotV), 0.0f, nDotV);
    glm::vec2 sum(0.0f);
    for (uint32_t i = 0; i < kSamples; ++i) {
        const float u1 = (float(i) + 0.5f) / float(kSamples), u2 = radicalInverse(i);
        const float cosTheta = std::sqrt((1.0f - u2) / (1.0f + (a2 - 1.0f) * u2));
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const float phi = 2.0f * kPi * u1;
        const glm::vec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
        const float vDotH = glm::dot(v, h);
        const float nDotL = 2.0f * vDotH * h.z - v.z;
        if (nDotL <= 0.0f || vDotH <= 0.0f) continue;
        // Height-correlated Smith, as shaders/include/brdf.glsl's visibilitySmithGgx.
        const float visibility = 0.5f / (nDotL * std::sqrt(nDotV * nDotV * (1.0f - a2) + a2) +
                                         nDotV * std::sqrt(nDotL * nDotL * (1.0f - a2) + a2));
        const float weight = visibility * 4.0f * nDotL * vDotH / cosTheta;
        const float x = 1.0f - vDotH, fc = x * x * x * x * x;
        sum += glm::vec2((1.0f - fc) * weight, fc * weight);
    }
    return sum / float(kSamples);
}

}  // namespace

const std::vector<glm::vec2>& splitSumTable() {
    static const std::vector<glm::vec2> table = [] {
        std::vector<glm::vec2> t;
        t.reserve(kSplitSumSize * kSplitSumSize);
        for (uint32_t row = 0; row < kSplitSumSize; ++row)
            for (uint32_t column = 0; column < kSplitSumSize; ++column)
                t.push_back(integrate((float(column) + 0.5f) / kSplitSumSize, (float(row) + 0.5f) / kSplitSumSize));
        return t;
    }();
    return table;
}

glm::vec2 splitSumLookup(float nDotV, float roughness) {
    const std::vector<glm::vec2>& table = splitSumTable();
    const float last = float(kSplitSumSize - 1);
    const float x = std::clamp(nDotV * kSplitSumSize - 0.5f, 0.0f, last);
    const float y = std::clamp(roughness * kSplitSumSize - 0.5f, 0.0f, last);
    const auto x0 = uint32_t(x), y0 = uint32_t(y);
    const uint32_t x1 = std::min(x0 + 1, kSplitSumSize - 1), y1 = std::min(y0 + 1, kSplitSumSize - 1);
    const float fx = x - float(x0), fy = y - float(y0);
    const auto at = [&](uint32_t cx, uint32_t cy) { return table[cy * kSplitSumSize + cx]; };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

}  // namespace engine
