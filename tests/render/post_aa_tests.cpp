// The post pass against analytic coverage: a straight edge at a slight angle
// between an emissive half-plane and black. Each pixel's exact value is the
// fraction of its area the half-plane covers, times the emission, in linear
// light.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "reflect/scene/camera.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

constexpr uint32_t kSize = 64;
constexpr float kEmission = 0.5f;  // linear; stored as sRGB byte 188

// The half-plane dot(p, normal) > 0 of the z = 0 plane, through the origin,
// its edge turned `degrees` from the vertical.
struct Edge {
    glm::vec2 normal;
};

Edge edgeAt(float degrees) {
    const float a = glm::radians(degrees);
    return {{std::cos(a), std::sin(a)}};
}

// The half-plane: a large emissive quad whose one edge passes through the
// origin (its other edges lie outside the frame), turned about the view axis.
engine::Scene halfPlaneScene(float degrees) {
    test::SceneBuilder b;
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 0, 1));
    b.addQuad({2.5f, 0, 0}, 5.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(test::emissiveMaterial(glm::vec3(kEmission))),
              turn);
    b.addNoLight();
    return b.build();
}

// Orthographic, looking down -Z: the frame spans [-1, 1] in x and y, with
// pixel row 0 at the top (+y).
engine::View frontOrthographic() {
    engine::View view = engine::viewLookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 10.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(1.0f, 1.0f, 0.1f, 10.0f);
    return view;
}

glm::vec2 worldAt(float px, float py) { return {px / kSize * 2.0f - 1.0f, 1.0f - py / kSize * 2.0f}; }

// The covered fraction of pixel (x, y), from a 32 x 32 grid over its area.
float coverage(const Edge& edge, uint32_t x, uint32_t y) {
    constexpr int kGrid = 32;
    int inside = 0;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i)
            if (glm::dot(worldAt(x + (i + 0.5f) / kGrid, y + (j + 0.5f) / kGrid), edge.normal) > 0.0f) ++inside;
    return float(inside) / (kGrid * kGrid);
}

// Distance of the pixel's centre from the edge, in pixels.
float pixelsFromEdge(const Edge& edge, uint32_t x, uint32_t y) {
    return std::abs(glm::dot(worldAt(x + 0.5f, y + 0.5f), edge.normal)) * kSize / 2.0f;
}

test::RenderRequest request(engine::PostFilter post, uint32_t supersampling = 1, uint32_t size = kSize) {
    test::RenderRequest r;
    r.width = r.height = size;
    r.settings.tonemap = engine::Tonemap::None;  // the emission as it is
    r.settings.sky.intensity = 0.0f;             // on black
    r.post = post;
    r.supersampling = supersampling;
    return r;
}

// Over the pixels the edge crosses: the mean |value - coverage * emission|
// in linear light, in units of the emission.
struct EdgeError {
    double mean = 0.0, max = 0.0;
    int pixels = 0;
};
EdgeError edgeError(const engine::Pixels& p, const Edge& edge) {
    EdgeError e;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const float c = coverage(edge, x, y);
            if (c <= 0.0f || c >= 1.0f) continue;
            const double error = std::abs(test::pixelLinear(p, x, y).g / kEmission - c);
            e.mean += error;
            e.max = std::max(e.max, error);
            ++e.pixels;
        }
    if (e.pixels) e.mean /= e.pixels;
    return e;
}

const float kAngles[] = {4.0f, 86.0f};  // a nearly vertical edge, and a nearly horizontal one

TEST(PostAa, WithoutAntiAliasingEdgePixelsAreOneColourOrTheOther) {
    for (float degrees : kAngles) {
        const Edge edge = edgeAt(degrees);
        const engine::Pixels p = test::render(halfPlaneScene(degrees), frontOrthographic(),
                                              request(engine::PostFilter::None));
        const uint8_t lit = p.at(kSize - 1, kSize / 2)[1];
        EXPECT_NEAR(test::srgbToLinear(lit), kEmission, 0.005f);
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                // Each pixel is lit exactly when its centre is inside.
                const bool inside = glm::dot(worldAt(x + 0.5f, y + 0.5f), edge.normal) > 0.0f;
                if (pixelsFromEdge(edge, x, y) > 0.01f) {
                    ASSERT_EQ(p.at(x, y)[1], inside ? lit : 0) << degrees << " degrees, pixel " << x << "," << y;
                }
            }
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(PostAa, FxaaBringsEdgePixelsCloserToTheirCoverage) {
    for (float degrees : kAngles) {
        const Edge edge = edgeAt(degrees);
        const engine::Scene scene = halfPlaneScene(degrees);
        const engine::Pixels none = test::render(scene, frontOrthographic(), request(engine::PostFilter::None));
        const engine::Pixels fxaa = test::render(scene, frontOrthographic(), request(engine::PostFilter::Fxaa));
        const EdgeError before = edgeError(none, edge), after = edgeError(fxaa, edge);
        ASSERT_GT(before.pixels, int(kSize));  // the edge crosses the whole frame
        // Aliased, the error is about a quarter of the emission on average.
        EXPECT_GT(before.mean, 0.15) << degrees << " degrees";
        EXPECT_LT(after.mean, 0.6 * before.mean) << degrees << " degrees: " << after.mean << " vs " << before.mean;

        int intermediate = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const uint8_t g = fxaa.at(x, y)[1];
                if (g != 0 && g != none.at(kSize - 1, kSize / 2)[1]) ++intermediate;
            }
        EXPECT_GT(intermediate, int(kSize) / 2) << degrees << " degrees";
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(PostAa, FxaaLeavesFlatRegionsExactlyAsTheyWere) {
    // Black and mid-grey alike, bit for bit: the filter neither touches
    // pixels away from edges nor encodes what is already encoded.
    for (float degrees : kAngles) {
        const Edge edge = edgeAt(degrees);
        const engine::Scene scene = halfPlaneScene(degrees);
        const engine::Pixels none = test::render(scene, frontOrthographic(), request(engine::PostFilter::None));
        const engine::Pixels fxaa = test::render(scene, frontOrthographic(), request(engine::PostFilter::Fxaa));
        ASSERT_EQ(fxaa.width, kSize);
        ASSERT_EQ(fxaa.height, kSize);
        int flat = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                if (pixelsFromEdge(edge, x, y) < 2.5f) continue;
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(fxaa.at(x, y)[c], none.at(x, y)[c]) << degrees << " degrees, pixel " << x << "," << y;
                ++flat;
            }
        EXPECT_GT(flat, int(kSize * kSize) / 2);
        // The grey side reads as the emission (byte 188), not encoded twice (224).
        EXPECT_NEAR(test::pixelLinear(fxaa, kSize - 1, kSize / 2).g, kEmission, 0.005f);
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(PostAa, FxaaReachesEdgesInEveryRowAndColumnOfAnOddSizedImage) {
    // FXAA finds edge pixels block by block: the blocks along the right and
    // bottom borders of an image whose sides are not multiples of the block
    // are partly outside it. A nearly vertical edge crosses every row, a
    // nearly horizontal one every column, and FXAA softens each of them all
    // along its length.
    constexpr uint32_t kOddSize = 61;
    for (float degrees : kAngles) {
        const engine::Scene scene = halfPlaneScene(degrees);
        const engine::Pixels none =
            test::render(scene, frontOrthographic(), request(engine::PostFilter::None, 1, kOddSize));
        const engine::Pixels fxaa =
            test::render(scene, frontOrthographic(), request(engine::PostFilter::Fxaa, 1, kOddSize));
        ASSERT_EQ(fxaa.width, kOddSize);
        ASSERT_EQ(fxaa.height, kOddSize);
        const bool vertical = degrees < 45.0f;
        for (uint32_t line = 0; line < kOddSize; ++line) {
            int softened = 0;
            for (uint32_t along = 0; along < kOddSize; ++along) {
                const uint32_t x = vertical ? along : line, y = vertical ? line : along;
                if (fxaa.at(x, y)[1] != none.at(x, y)[1]) ++softened;
            }
            EXPECT_GT(softened, 0) << degrees << " degrees, " << (vertical ? "row " : "column ") << line;
        }
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(PostAa, FxaaFiltersEveryPixelOfAnImageThatIsAllEdges) {
    // A one-pixel checkerboard: every pixel differs from its four neighbours
    // by the whole range, so every pixel is an edge, and stands out from its
    // neighbourhood (a low-pass 2/3 away), so FXAA blends each of them by
    // 0.41 of a pixel. More than 65535 workgroups of the filter's 64 pixels:
    // the list is filtered in rows of workgroups.
    constexpr uint32_t kWidth = 2048, kHeight = 2049;
    static_assert(uint64_t(kWidth) * kHeight > 65535u * 64u);
    engine::Image board{"checkerboard", kWidth, kHeight, std::vector<uint8_t>(size_t(kWidth) * kHeight * 4, 255)};
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x)
            if ((x + y) % 2) std::fill_n(&board.rgba8[(size_t(y) * kWidth + x) * 4], 3, uint8_t(0));
    test::SceneBuilder b;
    engine::Material m = test::emissiveMaterial(glm::vec3(1.0f));
    m.emissiveTexture.texture = b.addTexture(board);
    // The frame's square [-1, 1]^2, texel centres on pixel centres.
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addNoLight();
    test::RenderRequest r = request(engine::PostFilter::None);
    r.width = kWidth;
    r.height = kHeight;
    const engine::Pixels none = test::render(b.build(), frontOrthographic(), r);
    r.post = engine::PostFilter::Fxaa;
    const engine::Pixels fxaa = test::render(b.build(), frontOrthographic(), r);
    ASSERT_EQ(fxaa.width, kWidth);
    ASSERT_EQ(fxaa.height, kHeight);
    size_t unfiltered = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const uint8_t expected = (x + y) % 2 ? 0 : 255;
            ASSERT_EQ(none.at(x, y)[1], expected) << "pixel " << x << "," << y;
            if (fxaa.at(x, y)[1] == expected) ++unfiltered;
        }
    EXPECT_EQ(unfiltered, 0u);
    EXPECT_VALIDATION_SILENT();
}

TEST(PostAa, SupersamplingAveragesEachPixelsSamplesInLinearLight) {
    // n x n samples on a grid: a pixel's value is the covered fraction of
    // its samples, which differs from its exact coverage by at most 1/(2n)
    // for a near-axial edge (n columns of samples, each all in or all out)
    // and by about 1/(n*n) on average.
    for (uint32_t n : {2u, 4u}) {
        for (float degrees : kAngles) {
            const Edge edge = edgeAt(degrees);
            const engine::Pixels p = test::render(halfPlaneScene(degrees), frontOrthographic(),
                                                  request(engine::PostFilter::Supersample, n));
            ASSERT_EQ(p.width, kSize);
            ASSERT_EQ(p.height, kSize);
            const EdgeError e = edgeError(p, edge);
            const double byte = 0.01;  // an sRGB byte step around the emission, relative to it
            EXPECT_LT(e.max, 0.5 / n + 0.03 + byte) << n << "x" << n << ", " << degrees << " degrees";
            EXPECT_LT(e.mean, 1.0 / (n * n) + byte) << n << "x" << n << ", " << degrees << " degrees";
            // Flat regions keep their value: the box filter neither darkens nor encodes twice.
            EXPECT_NEAR(test::pixelLinear(p, kSize - 1, kSize / 2).g, kEmission, 0.005f);
            EXPECT_EQ(p.at(0, kSize / 2)[1], 0);
        }
    }
    EXPECT_VALIDATION_SILENT();
}

// What the upscale must give: the image the main pass draws in a `drawn` x
// `drawn` corner (one sample a texel: the emission where the texel's centre
// is on the half-plane, else black), filtered on the CPU by Catmull-Rom over
// the 4 x 4 texels around the pixel, clamped to the corner, in units of the
// emission's stored (sRGB-encoded) value: the filter weighs stored values,
// and black is stored as 0.
float expectedUpscale(const Edge& edge, uint32_t drawn, uint32_t x, uint32_t y) {
    const float toOutput = float(kSize) / float(drawn);
    const auto texel = [&](int i, int j) {
        i = std::clamp(i, 0, int(drawn) - 1);
        j = std::clamp(j, 0, int(drawn) - 1);
        return glm::dot(worldAt((i + 0.5f) * toOutput, (j + 0.5f) * toOutput), edge.normal) > 0.0f ? 1.0f : 0.0f;
    };
    const auto weights = [](float f) {
        return std::array<float, 4>{f * (-0.5f + f * (1.0f - 0.5f * f)), 1.0f + f * f * (-2.5f + 1.5f * f),
                                    f * (0.5f + f * (2.0f - 1.5f * f)), f * f * (-0.5f + 0.5f * f)};
    };
    const glm::vec2 position = glm::vec2(x + 0.5f, y + 0.5f) / toOutput;
    const glm::vec2 before = glm::floor(position - 0.5f);
    const glm::vec2 f = position - 0.5f - before;
    const std::array<float, 4> wx = weights(f.x), wy = weights(f.y);
    float sum = 0.0f;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) sum += texel(int(before.x) - 1 + i, int(before.y) - 1 + j) * wx[i] * wy[j];
    return std::max(sum, 0.0f);  // the overshoot of its negative lobes stays (under 1 stored), as in the shader
}

TEST(PostAa, AtReducedResolutionTheUpscaleIsTheCatmullRomOfTheSmallImage) {
    // The main pass draws a corner of the scene image, the upscale stretches
    // it over the 64 x 64 output: every pixel is what the filter makes of the
    // analytic small image. Full resolution first, in the same target, so
    // that nothing of the corner's surroundings may leak in; then the
    // smallest scale (16), the viewer's floor (20), a half (32), an uneven
    // 9/16 (36) and 13/16 (52). Before each, a full frame all of the emission
    // (looking into the half-plane): a pixel the upscale left unwritten
    // would keep it.
    for (float degrees : kAngles) {
        const Edge edge = edgeAt(degrees);
        test::FrameRenderer frames(halfPlaneScene(degrees), request(engine::PostFilter::Fxaa));
        const float storedEmission = test::pixelBytes(frames.frame(frontOrthographic()), kSize - 1, kSize / 2).g;
        ASSERT_NEAR(test::srgbToLinear(storedEmission), kEmission, 0.005f);
        engine::View inside = frontOrthographic();
        inside.view = glm::translate(inside.view, -2.5f * glm::vec3(edge.normal, 0.0f));
        for (float scale : {0.25f, 0.3125f, 0.5f, 0.5625f, 0.8125f}) {
            const uint32_t drawn = uint32_t(std::lround(kSize * scale));
            frames.request().settings.resolutionScale = 1.0f;
            const engine::Pixels bright = frames.frame(inside);
            ASSERT_EQ(test::pixelBytes(bright, 0, 0).g, storedEmission);
            ASSERT_EQ(test::pixelBytes(bright, kSize - 1, kSize - 1).g, storedEmission);
            frames.request().settings.resolutionScale = scale;
            const engine::Pixels p = frames.frame(frontOrthographic());
            ASSERT_EQ(p.width, kSize);
            ASSERT_EQ(p.height, kSize);
            int edgePixels = 0;
            for (uint32_t y = 0; y < kSize; ++y)
                for (uint32_t x = 0; x < kSize; ++x) {
                    const float expected = expectedUpscale(edge, drawn, x, y);
                    EXPECT_NEAR(test::pixelBytes(p, x, y).g / storedEmission, expected, 0.01f)
                        << degrees << " degrees, scale " << scale << ", pixel " << x << "," << y;
                    edgePixels += expected > 0.0f && expected != 1.0f ? 1 : 0;
                }
            EXPECT_GT(edgePixels, int(kSize));  // the filter did blend across the edge
        }
    }
    EXPECT_VALIDATION_SILENT();
}

}  // namespace

