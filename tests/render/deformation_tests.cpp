// Skinning and morph targets on the GPU: the posed vertices the deformation
// pass writes, read back and compared with glTF's formulas; what they draw;
// that an unchanged pose costs nothing; and that probes see poses change.

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "deformed_documents.h"
#include "gltf_files.h"
#include "reflect/load/scene_loader.h"
#include "reflect/scene/animate.h"
#include "reflect/vulkan/commands.h"
#include "test_support.h"
#include "validation.h"

namespace {

engine::Scene loadDocument(const std::string& name, const gltf::GltfBuilder& document) {
    return engine::loadScene(test::writeGltf(test::outputDir(name), name, document.json()));
}

// The posed vertices of deformed primitive `index`, read from the vertex buffer.
std::vector<engine::Vertex> posedVertices(test::FrameRenderer& frames, size_t index = 0) {
    const engine::GpuScene& gpu = frames.scene().gpu();
    const engine::GpuScene::DeformedPrimitive& d = gpu.deformedPrimitives().at(index);
    const engine::Scene& scene = gpu.scene();
    const uint32_t count = scene.meshes[size_t(scene.meshInstances[d.instance].mesh)].primitives[d.primitive].vertexCount;
    const VkDeviceSize bytes = VkDeviceSize(count) * sizeof(engine::Vertex);
    engine::Buffer host(frames.context(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    engine::OneShotCommands commands(frames.context());
    commands.run([&](VkCommandBuffer cmd) {
        const VkBufferCopy copy{VkDeviceSize(d.posedFirstVertex) * sizeof(engine::Vertex), 0, bytes};
        vkCmdCopyBuffer(cmd, gpu.vertexBuffer(), host.handle(), 1, &copy);
    });
    std::vector<engine::Vertex> vertices(count);
    std::memcpy(static_cast<void*>(vertices.data()), host.mapped(), bytes);
    return vertices;
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, const std::string& what, float tolerance = 1e-5f) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " component " << c;
}

// Straight at the plane z = 0 from +Z, orthographic, x in [-1.5, 1.5] and y
// in [-0.5, 2.5]: world (x, y) is at pixel ((x + 1.5) / 3, (2.5 - y) / 3) * size.
engine::View barView() {
    engine::View view = engine::viewLookAt({0, 1, 5}, {0, 1, 0}, {0, 1, 0}, 0.8f, 1.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(1.5f, 1.5f, 0.1f, 10.0f);
    return view;
}

test::RenderRequest emissiveRequest(uint32_t size) {
    test::RenderRequest r;
    r.width = r.height = size;
    r.settings.tonemap = engine::Tonemap::None;
    r.settings.sky.intensity = 0.0f;
    return r;
}

glm::vec3 pixelAt(const engine::Pixels& p, glm::vec2 world) {
    const glm::vec2 uv((world.x + 1.5f) / 3.0f, (2.5f - world.y) / 3.0f);
    return test::pixelLinear(p, uint32_t(uv.x * float(p.width)), uint32_t(uv.y * float(p.height)));
}

TEST(Deformation, SkinnedVerticesAreWhereTheSkinPutsThem) {
    struct Case {
        float degrees;
        bool secondSet, shiftTarget, inverseBind;
    };
    for (const Case& c : {Case{90, false, false, true}, Case{150, true, false, true}, Case{45, false, true, true},
                          Case{30, false, false, false}}) {
        test::SkinnedBar bar;
        bar.elbowDegrees = c.degrees;
        bar.secondSet = c.secondSet;
        bar.shiftTarget = c.shiftTarget;
        bar.inverseBindMatrices = c.inverseBind;
        test::FrameRenderer frames(loadDocument("skinned_bar", bar.document()), emissiveRequest(16));
        frames.frame(barView());
        const std::vector<engine::Vertex> posed = posedVertices(frames);
        ASSERT_EQ(posed.size(), 10u);
        const glm::vec3 turned = glm::vec3(bar.jointWorld(1) * glm::vec4(1, 0, 0, 0));
        for (size_t i = 0; i < posed.size(); ++i) {
            const std::string what = std::to_string(c.degrees) + " degrees, vertex " + std::to_string(i);
            expectNear(posed[i].position, bar.posed(i), what + " position");
            expectNear(posed[i].normal, {0, 0, 1}, what + " normal");
            // The tangent frame turns with the skin: the blend of each joint's
            // turn of +X, made a unit vector again.
            const float w = bar.jointOneWeight(i);
            expectNear(glm::vec3(posed[i].tangent), glm::normalize((1.0f - w) * glm::vec3(1, 0, 0) + w * turned),
                       what + " tangent");
            EXPECT_EQ(posed[i].tangent.w, 1.0f) << what;
        }
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(Deformation, MorphedVerticesFollowTheirWeightsMidAnimationToo) {
    test::MorphedQuad quad;
    quad.nodeWeights = {0.25f, 1.0f};
    quad.animation = true;
    engine::Scene scene = loadDocument("morphed_quad", quad.document());
    test::FrameRenderer frames(scene, emissiveRequest(16));
    for (float seconds : {-1.0f, 0.5f, 1.5f}) {
        // -1: not animated, the node's weights; else the channel's, linear
        // from (0, 0) at 0 s to (1, 0.5) at 2 s.
        if (seconds >= 0.0f) engine::animateScene(frames.scene().scene(), seconds);
        const glm::vec2 weights = seconds < 0.0f ? glm::vec2(0.25f, 1.0f) : glm::vec2(0.5f, 0.25f) * seconds;
        frames.frame(barView());
        const std::vector<engine::Vertex> posed = posedVertices(frames);
        ASSERT_EQ(posed.size(), 4u);
        for (size_t corner = 0; corner < 4; ++corner) {
            const std::string what = "at " + std::to_string(seconds) + " s, corner " + std::to_string(corner);
            expectNear(posed[corner].position, test::MorphedQuad::position(corner, weights), what + " position");
            expectNear(posed[corner].normal, test::MorphedQuad::normal(weights), what + " normal");
            expectNear(glm::vec3(posed[corner].tangent), {1, 0, 0}, what + " tangent");
        }
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(Deformation, ABentBarDrawsWhereItsJointsPutIt) {
    for (const auto stage : {engine::DeformationStage::ComputePass, engine::DeformationStage::VertexShader}) {
        const bool vertex = stage == engine::DeformationStage::VertexShader;
        SCOPED_TRACE(vertex ? "posed in the vertex shader" : "posed in the deformation pass");
        test::SkinnedBar bar;  // bent a quarter turn: the upper half points along -X at y = 1
        test::RenderRequest request = emissiveRequest(96);
        request.upload.deformation = stage;
        test::FrameRenderer frames(loadDocument(vertex ? "bent_bar_vertex" : "bent_bar", bar.document()), request);
        const engine::Pixels p = frames.frame(barView());
        engine::writeImage(test::outputDir(vertex ? "bent_bar_vertex_image" : "bent_bar_image") / "bent_bar.png", p);
        const glm::vec3 red(1, 0, 0), black(0.0f);
        for (glm::vec2 lit : {glm::vec2(0, 0.3f), glm::vec2(0, 0.8f), glm::vec2(-0.5f, 1.05f), glm::vec2(-0.9f, 1.0f)})
            EXPECT_EQ(pixelAt(p, lit), red) << lit.x << "," << lit.y;
        // Where the upper half was, and where node 2's ignored translation would put it.
        for (glm::vec2 dark : {glm::vec2(0, 1.6f), glm::vec2(0, 2.2f), glm::vec2(-0.5f, 1.4f), glm::vec2(1.0f, 1.0f)})
            EXPECT_EQ(pixelAt(p, dark), black) << dark.x << "," << dark.y;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(Deformation, AMorphedQuadDrawsWhereItsWeightsPutItMidAnimation) {
    for (const auto stage : {engine::DeformationStage::ComputePass, engine::DeformationStage::VertexShader}) {
        const bool vertex = stage == engine::DeformationStage::VertexShader;
        SCOPED_TRACE(vertex ? "posed in the vertex shader" : "posed in the deformation pass");
        test::MorphedQuad quad;
        quad.animation = true;
        test::RenderRequest request = emissiveRequest(96);
        request.upload.deformation = stage;
        const std::string name = vertex ? "morphed_quad_vertex" : "morphed_quad_pass";
        test::FrameRenderer frames(loadDocument(name, quad.document()), request);
        // At 1 s the weights are (0.5, 0.25): the top edge raised to y = 1.5,
        // corner 0 pushed to x = -0.125.
        engine::animateScene(frames.scene().scene(), 1.0f);
        const engine::Pixels p = frames.frame(barView());
        engine::writeImage(test::outputDir(name + "_image") / "quad.png", p);
        const glm::vec3 green(0, 1, 0), black(0.0f);
        for (glm::vec2 lit : {glm::vec2(0.5f, 1.3f), glm::vec2(0.9f, 1.45f), glm::vec2(-0.05f, 0.05f)})
            EXPECT_EQ(pixelAt(p, lit), green) << lit.x << "," << lit.y;
        for (glm::vec2 dark : {glm::vec2(0.5f, 1.6f), glm::vec2(-0.1f, 1.0f), glm::vec2(1.1f, 0.5f)})
            EXPECT_EQ(pixelAt(p, dark), black) << dark.x << "," << dark.y;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(Deformation, TheVertexShaderPosesWhatTheDeformationPassPoses) {
    // The walker, lit, in its probe's reflection too, at two times of its
    // walk, in both frame slots, and its tangents as a debug view: skinned
    // positions, normals and tangents, drawn both ways, must give the same
    // images but for rounding.
    const engine::Scene walker = engine::loadScene(test::sourceDir() / "scenes" / "walker" / "walker.gltf");
    std::vector<engine::Pixels> images[2];
    for (const auto stage : {engine::DeformationStage::ComputePass, engine::DeformationStage::VertexShader}) {
        test::RenderRequest request;
        request.width = request.height = 128;
        request.probes = engine::ProbeOptions{};
        request.probes->size = 32;
        request.upload.deformation = stage;
        test::FrameRenderer frames(walker, request);
        ASSERT_GE(frames.scene().probeCount(), 1u);
        for (float seconds : {0.3f, 2.7f, 1.1f}) {
            engine::Scene& scene = frames.scene().scene();
            engine::animateScene(scene, seconds);
            // Close up, the walker fills the frame, the ball behind it.
            const auto skinned = std::find_if(scene.meshInstances.begin(), scene.meshInstances.end(),
                                              [](const engine::MeshInstance& m) { return m.deformed(); });
            ASSERT_NE(skinned, scene.meshInstances.end());
            engine::Bounds posed;
            for (const engine::Bounds& b : skinned->posedBounds) posed.extend(b);
            const glm::vec3 centre = posed.center();
            const glm::vec3 away = glm::normalize(glm::vec3(centre.x, 0.0f, centre.z)) * 2.5f;
            const engine::View view =
                engine::viewLookAt(centre + away + glm::vec3(0, 0.3f, 0), centre, {0, 1, 0}, glm::radians(45.0f), 1.0f);
            const bool tangents = seconds == 1.1f;
            frames.request().settings.debugView = tangents ? engine::DebugView::Tangent : engine::DebugView::None;
            images[int(stage)].push_back(frames.frame(view, seconds == 2.7f ? 1 : 0));
        }
    }
    const std::filesystem::path dir = test::outputDir("vertex_deformation");
    for (size_t i = 0; i < images[0].size(); ++i) {
        const engine::Pixels& pass = images[0][i];
        const engine::Pixels& vertex = images[1][i];
        const std::string name = "walker_" + std::to_string(i);
        engine::writeImage(dir / (name + "_pass.png"), pass);
        engine::writeImage(dir / (name + "_vertex.png"), vertex);
        ASSERT_EQ(pass.rgba.size(), vertex.rgba.size());
        int worst = 0;
        size_t differing = 0;
        for (size_t b = 0; b < pass.rgba.size(); ++b) {
            const int d = std::abs(int(pass.rgba[b]) - int(vertex.rgba[b]));
            worst = std::max(worst, d);
            differing += d > 2;
        }
        // A vertex a rounding error away can move an edge pixel's coverage.
        EXPECT_LE(differing, pass.rgba.size() / 1000) << name << ": worst difference " << worst;
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(Deformation, AnUnchangedPoseIsNotPosedAgain) {
    test::SkinnedBar bar;
    test::FrameRenderer frames(loadDocument("pose_once", bar.document()), emissiveRequest(16));
    auto posedInFrame = [&] {
        frames.frame(barView());
        const std::optional<engine::FrameTimings> timings = frames.renderer().timings(0);
        EXPECT_TRUE(timings);
        return timings ? timings->posedPrimitives : 99u;
    };
    // Posed once while the renderer warmed up, and not again.
    EXPECT_EQ(posedInFrame(), 0u);
    engine::Scene& scene = frames.scene().scene();
    scene.nodes[1].rotation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 0, 1));
    scene.nodes[1].local = glm::translate(glm::mat4(1.0f), scene.nodes[1].translation) * glm::mat4_cast(scene.nodes[1].rotation);
    engine::updatePose(scene);
    EXPECT_EQ(posedInFrame(), 1u);
    EXPECT_EQ(posedInFrame(), 0u);
    EXPECT_VALIDATION_SILENT();
}

TEST(Deformation, AProbeRecapturesTheFacesThatSeeAPoseChange) {
    // A mirror quad at x = 3 facing -X, whose probe sees the bar in its -X face.
    test::SkinnedBar bar;
    gltf::GltfBuilder g = bar.document();
    const int corners = g.addAccessor(std::vector<float>{0, -1, 1, 0, -1, -1, 0, 1, -1, 0, 1, 1}, "VEC3", gltf::kFloat,
                                      false, R"("min":[0,-1,-1],"max":[0,1,1])");
    const int indices = g.addAccessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", gltf::kUnsignedShort);
    g.materials.push_back(R"({"pbrMetallicRoughness":{"metallicFactor":1,"roughnessFactor":0}})");
    g.addMesh(R"("POSITION":)" + std::to_string(corners), R"("indices":)" + std::to_string(indices) + R"(,"material":1)");
    g.nodes.push_back(R"({"name":"mirror","mesh":1,"translation":[3,1,0]})");
    g.scenes = {R"({"nodes":[0,2,3]})"};
    test::RenderRequest request = emissiveRequest(16);
    request.probes = engine::ProbeOptions{};
    request.probes->size = 16;
    request.settings.probeUpdate = engine::ProbeUpdate::OnChange;
    test::FrameRenderer frames(loadDocument("probe_sees_pose", g), request);
    ASSERT_EQ(frames.scene().probeCount(), 1u);
    const engine::View view = engine::viewLookAt({6, 1, 0}, {3, 1, 0}, {0, 1, 0}, 0.8f, 1.0f);
    frames.frame(view);
    frames.frame(view);
    auto captures = [&](uint32_t face) { return frames.scene().probeSchedule().captures({0, face}); };
    EXPECT_EQ(frames.scene().probeSchedule().capturedFaces(), 6u);
    engine::Scene& scene = frames.scene().scene();
    scene.nodes[1].rotation = glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 0, 1));
    scene.nodes[1].local = glm::translate(glm::mat4(1.0f), scene.nodes[1].translation) * glm::mat4_cast(scene.nodes[1].rotation);
    engine::updatePose(scene);
    frames.frame(view);
    EXPECT_EQ(captures(1), 2u);  // -X: it sees the bar
    EXPECT_EQ(captures(0), 1u);  // +X: it looks away
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
