#include "walker.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace walker {
namespace {

constexpr float kPi = 3.14159265358979f;

// The skeleton in its bind pose (standing, arms down, facing +Z): each joint
// at `offset` from its parent; the character's feet at y = 0.
struct Joint {
    const char* name;
    int parent;  // -1: the root (hips)
    glm::vec3 offset;
};
const Joint kJoints[] = {
    {"hips", -1, {0.0f, 1.0f, 0.0f}},          {"spine", 0, {0.0f, 0.05f, 0.0f}},
    {"head", 1, {0.0f, 0.5f, 0.0f}},           {"upper_leg.L", 0, {0.1f, -0.05f, 0.0f}},
    {"lower_leg.L", 3, {0.0f, -0.45f, 0.0f}},  {"upper_leg.R", 0, {-0.1f, -0.05f, 0.0f}},
    {"lower_leg.R", 5, {0.0f, -0.45f, 0.0f}},  {"upper_arm.L", 1, {0.24f, 0.4f, 0.0f}},
    {"lower_arm.L", 7, {0.02f, -0.3f, 0.0f}},  {"upper_arm.R", 1, {-0.24f, 0.4f, 0.0f}},
    {"lower_arm.R", 9, {-0.02f, -0.3f, 0.0f}},
};
constexpr int kJointCount = int(sizeof(kJoints) / sizeof(kJoints[0]));

glm::vec3 bindPosition(int joint) {
    glm::vec3 p(0.0f);
    for (int j = joint; j >= 0; j = kJoints[j].parent) p += kJoints[j].offset;
    return p;
}

struct Mesh {
    std::vector<float> positions, normals, tangents, colors, weights;
    std::vector<uint8_t> joints;
    std::vector<uint32_t> indices;

    uint32_t vertexCount() const { return uint32_t(positions.size() / 3); }
    void add(glm::vec3 p, glm::vec3 n, glm::vec3 t, glm::vec4 color, int joint0, int joint1, float weight1) {
        positions.insert(positions.end(), {p.x, p.y, p.z});
        normals.insert(normals.end(), {n.x, n.y, n.z});
        tangents.insert(tangents.end(), {t.x, t.y, t.z, 1.0f});
        colors.insert(colors.end(), {color.r, color.g, color.b, color.a});
        joints.insert(joints.end(), {uint8_t(joint0), uint8_t(joint1), 0, 0});
        weights.insert(weights.end(), {1.0f - weight1, weight1, 0.0f, 0.0f});
    }
};

// A closed tube of `radius` along a bone from its joint to `end`; the rings
// near the joint blend into the parent bone so that the skin bends smoothly.
void addLimb(Mesh& mesh, int joint, glm::vec3 end, float radius, glm::vec4 color, int detail) {
    const int kSegments = 14 * detail, kRings = 8 * detail;
    const glm::vec3 start = bindPosition(joint);
    const glm::vec3 axis = glm::normalize(end - start);
    const glm::vec3 side = glm::normalize(glm::cross(std::abs(axis.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0), axis));
    const glm::vec3 front = glm::cross(axis, side);
    const int parent = kJoints[joint].parent;
    const uint32_t first = mesh.vertexCount();
    for (int r = 0; r <= kRings; ++r) {
        const float t = float(r) / kRings;
        // At the joint half the parent's, a quarter a ring later, none after.
        const float parentWeight = parent < 0 ? 0.0f : r == 0 ? 0.5f : r == 1 ? 0.25f : 0.0f;
        for (int s = 0; s <= kSegments; ++s) {
            const float a = 2.0f * kPi * float(s) / kSegments;
            const glm::vec3 n = std::cos(a) * side + std::sin(a) * front;
            const glm::vec3 tangent = -std::sin(a) * side + std::cos(a) * front;
            mesh.add(start + t * (end - start) + radius * n, n, tangent, color, joint, std::max(parent, 0),
                     parentWeight);
        }
    }
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const uint32_t a = first + r * (kSegments + 1) + s, b = a + 1, c = a + kSegments + 1, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    // Flat caps at both ends.
    for (int end_ = 0; end_ < 2; ++end_) {
        const glm::vec3 centre = end_ == 0 ? start : end;
        const glm::vec3 n = end_ == 0 ? -axis : axis;
        const uint32_t hub = mesh.vertexCount();
        mesh.add(centre, n, side, color, joint, 0, 0.0f);
        for (int s = 0; s <= kSegments; ++s) {
            const float a = 2.0f * kPi * float(s) / kSegments;
            mesh.add(centre + radius * (std::cos(a) * side + std::sin(a) * front), n, side, color, joint, 0, 0.0f);
        }
        for (int s = 0; s < kSegments; ++s) {
            const uint32_t a = hub + 1 + s, b = a + 1;
            if (end_ == 0) mesh.indices.insert(mesh.indices.end(), {hub, a, b});
            else mesh.indices.insert(mesh.indices.end(), {hub, b, a});
        }
    }
}

// A UV sphere moved by one joint.
void addBall(Mesh& mesh, int joint, glm::vec3 centre, float radius, glm::vec4 color, int detail) {
    const int kSegments = 16 * detail, kRings = 10 * detail;
    const uint32_t first = mesh.vertexCount();
    for (int r = 0; r <= kRings; ++r) {
        const float polar = kPi * float(r) / kRings;
        for (int s = 0; s <= kSegments; ++s) {
            const float a = 2.0f * kPi * float(s) / kSegments;
            const glm::vec3 n(std::sin(polar) * std::sin(a), std::cos(polar), std::sin(polar) * std::cos(a));
            mesh.add(centre + radius * n, n, glm::vec3(std::cos(a), 0.0f, -std::sin(a)), color, joint, 0, 0.0f);
        }
    }
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const uint32_t a = first + r * (kSegments + 1) + s, b = a + 1, c = a + kSegments + 1, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
}

// 16-bit indices where they fit (the committed scene's; 65535 is not an index), else 32-bit.
int addIndices(gltf::GltfBuilder& g, const Mesh& mesh) {
    if (mesh.vertexCount() > 65535) return g.addAccessor(mesh.indices, "SCALAR", gltf::kUnsignedInt);
    const std::vector<uint16_t> shortIndices(mesh.indices.begin(), mesh.indices.end());
    return g.addAccessor(shortIndices, "SCALAR", gltf::kUnsignedShort);
}

Mesh characterMesh(int detail) {
    const glm::vec4 shirt(0.15f, 0.35f, 0.8f, 1.0f), trousers(0.2f, 0.2f, 0.25f, 1.0f), skin(0.9f, 0.7f, 0.55f, 1.0f);
    Mesh mesh;
    addLimb(mesh, 1, bindPosition(2) - glm::vec3(0, 0.03f, 0), 0.16f, shirt, detail);  // torso
    addBall(mesh, 2, bindPosition(2) + glm::vec3(0, 0.15f, 0), 0.13f, skin, detail);
    for (int side = 0; side < 2; ++side) {
        const int upperLeg = 3 + 2 * side, upperArm = 7 + 2 * side;
        addLimb(mesh, upperLeg, bindPosition(upperLeg + 1), 0.075f, trousers, detail);
        addLimb(mesh, upperLeg + 1, bindPosition(upperLeg + 1) - glm::vec3(0, 0.45f, 0), 0.06f, trousers, detail);
        addLimb(mesh, upperArm, bindPosition(upperArm + 1), 0.05f, shirt, detail);
        addLimb(mesh, upperArm + 1, bindPosition(upperArm + 1) + glm::vec3(0, -0.28f, 0.0f), 0.042f, skin, detail);
    }
    return mesh;
}

std::string numbers(const std::vector<float>& values) {
    std::vector<std::string> items;
    for (float v : values) items.push_back(gltf::number(v));
    return gltf::array(items);
}

std::string quatJson(const glm::quat& q) { return numbers({q.x, q.y, q.z, q.w}); }

// Adds a sampler and its channel to an animation's JSON lists.
struct AnimationJson {
    std::vector<std::string> samplers, channels;

    void add(gltf::GltfBuilder& g, const std::vector<float>& times, const std::vector<float>& values, int node,
             const char* path) {
        const int input = g.addAccessor(times, "SCALAR", gltf::kFloat, false,
                                        "\"min\":[" + gltf::number(times.front()) + "],\"max\":[" +
                                            gltf::number(times.back()) + "]");
        const int output = g.addAccessor(values, std::string(path) == "rotation" ? "VEC4" : "VEC3", gltf::kFloat);
        channels.push_back(R"({"sampler":)" + std::to_string(samplers.size()) + R"(,"target":{"node":)" +
                           std::to_string(node) + R"(,"path":")" + path + "\"}}");
        samplers.push_back(R"({"input":)" + std::to_string(input) + R"(,"output":)" + std::to_string(output) + "}");
    }
    std::string json(const std::string& name) const {
        return R"({"name":")" + name + R"(","samplers":)" + gltf::array(samplers) + R"(,"channels":)" +
               gltf::array(channels) + "}";
    }
};

// The walk cycle, sampled every 1/16 s over one second: a joint's rotation
// about X as a function of the phase (0..1).
void addSwing(gltf::GltfBuilder& g, AnimationJson& a, int node, float (*degrees)(float)) {
    std::vector<float> times, values;
    for (int k = 0; k <= 16; ++k) {
        const float t = float(k) / 16.0f;
        times.push_back(t);
        const glm::quat q = glm::angleAxis(glm::radians(degrees(t)), glm::vec3(1, 0, 0));
        values.insert(values.end(), {q.x, q.y, q.z, q.w});
    }
    a.add(g, times, values, node, "rotation");
}

float wave(float phase) { return std::sin(2.0f * kPi * phase); }
// Positive X rotations swing a leg backward (the character faces +Z).
float leftLeg(float t) { return -28.0f * wave(t); }
float rightLeg(float t) { return 28.0f * wave(t); }
float leftKnee(float t) { return 8.0f + 32.0f * std::max(0.0f, wave(t + 0.25f)); }
float rightKnee(float t) { return 8.0f + 32.0f * std::max(0.0f, wave(t + 0.75f)); }
float leftArm(float t) { return 22.0f * wave(t); }
float rightArm(float t) { return -22.0f * wave(t); }
float elbow(float) { return -18.0f; }

}  // namespace

gltf::GltfBuilder buildWalkerScene(int detail) {
    gltf::GltfBuilder g;
    g.asset = R"({"version":"2.0","generator":"reflect make_walker_scene"})";

    // Mesh 0: the character, one skinned primitive coloured per part.
    const Mesh body = characterMesh(detail);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (size_t i = 0; i < body.positions.size(); i += 3) {
        const glm::vec3 p(body.positions[i], body.positions[i + 1], body.positions[i + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const int position = g.addAccessor(body.positions, "VEC3", gltf::kFloat, false,
                                       "\"min\":" + numbers({lo.x, lo.y, lo.z}) + ",\"max\":" + numbers({hi.x, hi.y, hi.z}));
    const std::string attributes =
        R"("POSITION":)" + std::to_string(position) + R"(,"NORMAL":)" +
        std::to_string(g.addAccessor(body.normals, "VEC3", gltf::kFloat)) + R"(,"TANGENT":)" +
        std::to_string(g.addAccessor(body.tangents, "VEC4", gltf::kFloat)) + R"(,"COLOR_0":)" +
        std::to_string(g.addAccessor(body.colors, "VEC4", gltf::kFloat)) + R"(,"JOINTS_0":)" +
        std::to_string(g.addAccessor(body.joints, "VEC4", gltf::kUnsignedByte)) + R"(,"WEIGHTS_0":)" +
        std::to_string(g.addAccessor(body.weights, "VEC4", gltf::kFloat));
    g.addMesh(attributes, R"("indices":)" + std::to_string(addIndices(g, body)) +
                              R"(,"material":0)");
    g.meshes.back().insert(1, R"("name":"walker",)");
    // Mesh 1: the floor; mesh 2: the ball.
    const int floorPositions = g.addAccessor(std::vector<float>{-8, 0, 8, 8, 0, 8, 8, 0, -8, -8, 0, -8}, "VEC3",
                                             gltf::kFloat, false, R"("min":[-8,0,-8],"max":[8,0,8])");
    const int floorNormals = g.addAccessor(std::vector<float>{0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3", gltf::kFloat);
    const int floorIndices = g.addAccessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", gltf::kUnsignedShort);
    g.addMesh(R"("POSITION":)" + std::to_string(floorPositions) + R"(,"NORMAL":)" + std::to_string(floorNormals),
              R"("indices":)" + std::to_string(floorIndices) + R"(,"material":1)");
    Mesh ball;
    addBall(ball, 0, glm::vec3(0.0f), 0.6f, glm::vec4(1.0f), 1);
    g.addMesh(R"("POSITION":)" +
                  std::to_string(g.addAccessor(ball.positions, "VEC3", gltf::kFloat, false,
                                               R"("min":[-0.6,-0.6,-0.6],"max":[0.6,0.6,0.6])")) +
                  R"(,"NORMAL":)" + std::to_string(g.addAccessor(ball.normals, "VEC3", gltf::kFloat)),
              R"("indices":)" + std::to_string(addIndices(g, ball)) + R"(,"material":2)");
    g.materials = {
        R"({"name":"clothes and skin","pbrMetallicRoughness":{"metallicFactor":0,"roughnessFactor":0.6}})",
        R"({"name":"floor","pbrMetallicRoughness":{"baseColorFactor":[0.45,0.45,0.42,1],"metallicFactor":0,"roughnessFactor":0.85}})",
        R"({"name":"chrome","pbrMetallicRoughness":{"baseColorFactor":[0.95,0.95,0.95,1],"metallicFactor":1,"roughnessFactor":0.03}})"};

    // Nodes 0..10: the joints; 11: the skinned mesh; 12: the walker, facing
    // along its path; 13: the pivot it walks round; 14: the floor; 15: the
    // ball; 16: the camera; 17: the sun.
    for (int j = 0; j < kJointCount; ++j) {
        std::string node = R"({"name":")" + std::string(kJoints[j].name) + R"(","translation":)" +
                           numbers({kJoints[j].offset.x, kJoints[j].offset.y, kJoints[j].offset.z});
        std::vector<std::string> children;
        for (int c = 0; c < kJointCount; ++c)
            if (kJoints[c].parent == j) children.push_back(std::to_string(c));
        if (!children.empty()) node += R"(,"children":)" + gltf::array(children);
        g.nodes.push_back(node + "}");
    }
    g.nodes.push_back(R"({"name":"walker body","mesh":0,"skin":0})");
    g.nodes.push_back(R"({"name":"walker","translation":[2.2,0,0],"rotation":)" +
                      quatJson(glm::angleAxis(kPi, glm::vec3(0, 1, 0))) + R"(,"children":[0,11]})");
    g.nodes.push_back(R"({"name":"path","children":[12]})");
    g.nodes.push_back(R"({"name":"floor","mesh":1})");
    g.nodes.push_back(R"({"name":"chrome ball","mesh":2,"translation":[0,0.6,0]})");
    const glm::vec3 eye(0.0f, 2.4f, 6.5f), target(0.0f, 0.8f, 0.0f);
    const glm::vec3 forward = glm::normalize(target - eye);
    // A camera looks down its -Z: the rotation taking -Z to `forward` about X.
    const glm::quat look = glm::angleAxis(std::asin(forward.y), glm::vec3(1, 0, 0));
    g.nodes.push_back(R"({"name":"camera","camera":0,"translation":)" + numbers({eye.x, eye.y, eye.z}) +
                      R"(,"rotation":)" + quatJson(look) + "}");
    g.nodes.push_back(R"({"name":"sun","extensions":{"KHR_lights_punctual":{"light":0}},"rotation":)" +
                      quatJson(glm::angleAxis(glm::radians(-55.0f), glm::vec3(1, 0, 0)) *
                               glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0))) +
                      "}");
    g.cameras = {R"({"type":"perspective","perspective":{"yfov":0.7,"znear":0.1}})"};
    g.extraMembers = R"("scene":0,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional","intensity":3.0}]}})";
    g.scenes = {R"({"nodes":[13,14,15,16,17]})"};

    std::vector<float> inverseBinds;
    for (int j = 0; j < kJointCount; ++j) {
        const glm::vec3 p = bindPosition(j);  // the bind pose has no rotations
        for (float v : {1.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, -p.x, -p.y, -p.z, 1.f})
            inverseBinds.push_back(v);
    }
    std::vector<std::string> jointList;
    for (int j = 0; j < kJointCount; ++j) jointList.push_back(std::to_string(j));
    g.skins = {R"({"name":"walker","skeleton":0,"joints":)" + gltf::array(jointList) + R"(,"inverseBindMatrices":)" +
               std::to_string(g.addAccessor(inverseBinds, "MAT4", gltf::kFloat)) + "}"};

    AnimationJson cycle;
    addSwing(g, cycle, 3, leftLeg);
    addSwing(g, cycle, 4, leftKnee);
    addSwing(g, cycle, 5, rightLeg);
    addSwing(g, cycle, 6, rightKnee);
    addSwing(g, cycle, 7, leftArm);
    addSwing(g, cycle, 8, elbow);
    addSwing(g, cycle, 9, rightArm);
    addSwing(g, cycle, 10, elbow);
    std::vector<float> bobTimes, bob;
    for (int k = 0; k <= 16; ++k) {
        const float t = float(k) / 16.0f;
        bobTimes.push_back(t);
        bob.insert(bob.end(), {0.0f, 1.0f + 0.035f * std::cos(4.0f * kPi * t), 0.0f});
    }
    cycle.add(g, bobTimes, bob, 0, "translation");

    AnimationJson circle;
    std::vector<float> turnTimes, turn;
    for (int k = 0; k <= 16; ++k) {
        turnTimes.push_back(0.5f * float(k));
        const glm::quat q = glm::angleAxis(2.0f * kPi * float(k) / 16.0f, glm::vec3(0, 1, 0));
        turn.insert(turn.end(), {q.x, q.y, q.z, q.w});
    }
    circle.add(g, turnTimes, turn, 13, "rotation");
    g.animations = {cycle.json("walk cycle"), circle.json("circle")};
    return g;
}

}  // namespace walker
