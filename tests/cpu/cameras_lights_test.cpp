// Cameras and KHR_lights_punctual lights, their instances and their checks.

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "loader_test_support.h"
#include "reflect/scene/camera.h"

using namespace loader_test;

namespace {

std::string withCameras(const std::string& cameras, const std::string& nodes = "") {
    return R"({"asset":{"version":"2.0"},"cameras":[)" + cameras + "]" +
           (nodes.empty() ? "" : R"(,"nodes":[)" + nodes + "]") + "}";
}

std::string withLights(const std::string& lights, const std::string& nodes = "") {
    return R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],
               "extensions":{"KHR_lights_punctual":{"lights":[)" +
           lights + "]}}" + (nodes.empty() ? "" : R"(,"nodes":[)" + nodes + "]") + "}";
}

}  // namespace

TEST(Cameras, PerspectiveAndOrthographic) {
    TempDir dir;
    const engine::Scene scene = loadText(dir, withCameras(R"(
        {"name":"wide","type":"perspective","perspective":{"yfov":1.2,"aspectRatio":1.5,"znear":0.05,"zfar":200}},
        {"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}},
        {"type":"orthographic","orthographic":{"xmag":2,"ymag":3,"znear":0,"zfar":50}})"));
    ASSERT_EQ(scene.cameras.size(), 3u);
    const engine::Camera& wide = scene.cameras[0];
    EXPECT_EQ(wide.name, "wide");
    EXPECT_EQ(wide.type, engine::Camera::Type::Perspective);
    EXPECT_FLOAT_EQ(wide.yfov, 1.2f);
    EXPECT_FLOAT_EQ(wide.aspectRatio, 1.5f);
    EXPECT_FLOAT_EQ(wide.znear, 0.05f);
    EXPECT_FLOAT_EQ(wide.zfar, 200.0f);
    EXPECT_FLOAT_EQ(scene.cameras[1].aspectRatio, 0.0f);  // absent: the output's aspect
    EXPECT_FLOAT_EQ(scene.cameras[1].zfar, 0.0f);         // absent: infinite
    const engine::Camera& ortho = scene.cameras[2];
    EXPECT_EQ(ortho.type, engine::Camera::Type::Orthographic);
    EXPECT_FLOAT_EQ(ortho.xmag, 2.0f);
    EXPECT_FLOAT_EQ(ortho.ymag, 3.0f);
    EXPECT_FLOAT_EQ(ortho.znear, 0.0f);
    EXPECT_FLOAT_EQ(ortho.zfar, 50.0f);
}

TEST(Cameras, InstancesInNodeOrderWithWorldTransforms) {
    TempDir dir;
    const engine::Scene scene = loadText(
        dir, withCameras(R"({"type":"perspective","perspective":{"yfov":1,"znear":0.1}},
                            {"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}})",
                         R"({"camera":1,"translation":[0,0,5]},{"children":[2],"translation":[1,0,0]},{"camera":0})"));
    ASSERT_EQ(scene.cameraInstances.size(), 2u);
    EXPECT_EQ(scene.cameraInstances[0].node, 0);
    EXPECT_EQ(scene.cameraInstances[0].camera, 1);
    EXPECT_EQ(glm::vec3(scene.cameraInstances[0].world[3]), glm::vec3(0, 0, 5));
    EXPECT_EQ(scene.cameraInstances[1].node, 2);
    EXPECT_EQ(scene.cameraInstances[1].camera, 0);
    EXPECT_EQ(glm::vec3(scene.cameraInstances[1].world[3]), glm::vec3(1, 0, 0));
}

TEST(CameraErrors, NonsenseValuesAreRejected) {
    TempDir dir;
    expectTextError(dir, withCameras(R"({"type":"perspective","perspective":{"yfov":0,"znear":0.1}})"),
                    "camera 0 has yfov 0, expected more than 0");
    expectTextError(dir, withCameras(R"({"name":"c","type":"perspective","perspective":{"yfov":1,"znear":0}})"),
                    "camera 0 ('c') has znear 0, expected more than 0");
    expectTextError(dir, withCameras(R"({"type":"perspective","perspective":{"yfov":1,"znear":1,"zfar":0.5}})"),
                    "camera 0 has zfar 0.5, not more than znear 1");
    expectTextError(dir, withCameras(R"({"type":"perspective","perspective":{"yfov":1,"znear":1,"aspectRatio":-2}})"),
                    "camera 0 has a negative aspectRatio");
    expectTextError(dir,
                    withCameras(R"({"type":"orthographic","orthographic":{"xmag":0,"ymag":1,"znear":0,"zfar":1}})"),
                    "camera 0 has a zero xmag or ymag");
    expectTextError(dir,
                    withCameras(R"({"type":"orthographic","orthographic":{"xmag":1,"ymag":1,"znear":2,"zfar":2}})"),
                    "camera 0 has zfar 2, not more than znear 2");
    expectTextError(dir,
                    withCameras(R"({"type":"perspective","perspective":{"yfov":1,"znear":0.1}})", R"({"camera":1})"),
                    "node 0: camera 1 is out of range (the file has 1)");
}

TEST(Lights, DirectionalPointAndSpot) {
    TempDir dir;
    const engine::Scene scene = loadText(dir, withLights(R"(
        {"type":"directional","color":[1,0.5,0.25],"intensity":3},
        {"name":"bulb","type":"point","intensity":40,"range":12},
        {"type":"spot","spot":{"innerConeAngle":0.2,"outerConeAngle":0.6}})"));
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, engine::Light::Type::Directional);
    EXPECT_EQ(scene.lights[0].color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 3.0f);
    EXPECT_FLOAT_EQ(scene.lights[0].range, 0.0f);
    EXPECT_EQ(scene.lights[1].type, engine::Light::Type::Point);
    EXPECT_EQ(scene.lights[1].name, "bulb");
    EXPECT_EQ(scene.lights[1].color, glm::vec3(1));
    EXPECT_FLOAT_EQ(scene.lights[1].range, 12.0f);
    EXPECT_EQ(scene.lights[2].type, engine::Light::Type::Spot);
    EXPECT_FLOAT_EQ(scene.lights[2].innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(scene.lights[2].outerConeAngle, 0.6f);
    EXPECT_FLOAT_EQ(scene.lights[2].intensity, 1.0f);
}

TEST(Lights, NodesPlaceLights) {
    TempDir dir;
    const engine::Scene scene =
        loadText(dir, withLights(R"({"type":"point"},{"type":"directional"})",
                                 R"({"translation":[0,3,0],"extensions":{"KHR_lights_punctual":{"light":1}}},{},
                           {"extensions":{"KHR_lights_punctual":{"light":0}}})"));
    EXPECT_EQ(scene.nodes[0].light, 1);
    EXPECT_EQ(scene.nodes[1].light, -1);
    ASSERT_EQ(scene.lightInstances.size(), 2u);
    EXPECT_EQ(scene.lightInstances[0].node, 0);
    EXPECT_EQ(scene.lightInstances[0].light, 1);
    EXPECT_EQ(glm::vec3(scene.lightInstances[0].world[3]), glm::vec3(0, 3, 0));
    EXPECT_EQ(scene.lightInstances[1].node, 2);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(LightErrors, NonsenseValuesAreRejected) {
    TempDir dir;
    expectTextError(dir, withLights(R"({"type":"area"})"), "light 0 has an unknown type 'area'");
    expectTextError(dir, withLights(R"({"type":"point","intensity":-1})"), "light 0 has a negative intensity");
    expectTextError(dir, withLights(R"({"type":"point","range":-1})"), "light 0 has a negative range");
    expectTextError(dir, withLights(R"({"type":"point","color":[1,1]})"), "light 0 color has 2 numbers, expected 3");
    expectTextError(dir, withLights(R"({"type":"spot","spot":{"innerConeAngle":0.5,"outerConeAngle":0.5}})"),
                    "light 0 has cone angles 0.5 and 0.5, expected 0 <= inner < outer <= pi/2");
    expectTextError(dir, withLights(R"({"type":"spot","spot":{"outerConeAngle":2}})"),
                    "expected 0 <= inner < outer <= pi/2");
}

TEST(LightErrors, NodeLightOutOfRange) {
    TempDir dir;
    expectTextError(dir, withLights(R"({"type":"point"})", R"({"extensions":{"KHR_lights_punctual":{"light":1}}})"),
                    "node 0: light 1 is out of range (the file has 1)");
    expectTextError(dir, withLights(R"({"type":"point"})", R"({"extensions":{"KHR_lights_punctual":{"light":-3}}})"),
                    "node 0: light -3 is out of range");
    expectTextError(dir, withLights(R"({"type":"point"})", R"({"extensions":{"KHR_lights_punctual":{}}})"),
                    "node 0 KHR_lights_punctual names no light");
    expectTextError(dir, withLights(R"({"type":"point"})", R"({"extensions":{"KHR_lights_punctual":{"light":"one"}}})"),
                    "'light' is not an integer");
}

// glTF: yfov SHOULD be less than pi; a wider one is drawn narrowed, with a warning.
TEST(Cameras, AYfovOfPiOrMoreIsNarrowedWithAWarning) {
    TempDir dir;
    const engine::Scene scene = loadText(dir, withCameras(R"({"type":"perspective","perspective":{"yfov":3.2,"znear":0.1}})"));
    ASSERT_EQ(scene.cameras.size(), 1u);
    EXPECT_FLOAT_EQ(scene.cameras[0].yfov, 3.1f);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("camera 0 has yfov 3.2, not less than pi"), std::string::npos) << scene.warnings[0];
}

// A turntable's camera: at every angle the whole of a long box is in frame,
// from the same distance, the eye turned about the vertical axis.
TEST(Cameras, AnOrbitKeepsTheBoundsInFrameAtEveryAngle) {
    engine::Bounds box;
    box.extend(glm::vec3(-3.0f, 0.0f, -0.5f));
    box.extend(glm::vec3(5.0f, 1.0f, 0.5f));
    const glm::vec3 center = box.center();
    const float aspect = 16.0f / 9.0f, fov = glm::radians(45.0f);
    const engine::View front = engine::viewOrbitingBounds(box, fov, aspect, 0.0f);
    for (int step = 0; step < 16; ++step) {
        const float angle = float(step) * glm::two_pi<float>() / 16.0f;
        const engine::View v = engine::viewOrbitingBounds(box, fov, aspect, angle);
        EXPECT_NEAR(glm::length(v.eye - center), glm::length(front.eye - center), 1e-4f);
        // Counter-clockwise seen from above: +Z turns toward +X.
        const glm::vec3 turned = center + glm::vec3(glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0)) *
                                                    glm::vec4(front.eye - center, 0));
        EXPECT_NEAR(glm::length(v.eye - turned), 0.0f, 1e-4f) << "angle " << angle;
        // The view matrix agrees with the eye.
        EXPECT_NEAR(glm::length(glm::vec3(glm::inverse(v.view)[3]) - v.eye), 0.0f, 1e-3f);
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                                   (i & 4) ? box.max.z : box.min.z);
            const glm::vec4 clip = v.projection * v.view * glm::vec4(corner, 1.0f);
            ASSERT_GT(clip.w, 0.0f);
            EXPECT_LE(std::abs(clip.x / clip.w), 1.0f) << "angle " << angle << " corner " << i;
            EXPECT_LE(std::abs(clip.y / clip.w), 1.0f) << "angle " << angle << " corner " << i;
        }
    }
    const glm::vec3 quarter = engine::viewOrbitingBounds(box, fov, aspect, glm::half_pi<float>()).eye - center;
    EXPECT_GT(quarter.x, 0.0f) << "a quarter turn from the front should look from +X";
}
