#include "reflect/scene/animate.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace engine {
namespace {

glm::quat asQuat(const glm::vec4& v) { return glm::quat(v.w, v.x, v.y, v.z); }

// The channel's value at `t`, as xyz or a quaternion's xyzw.
glm::vec4 sample(const AnimationChannel& c, float t) {
    using Interpolation = AnimationChannel::Interpolation;
    const bool cubic = c.interpolation == Interpolation::CubicSpline;
    auto value = [&](size_t key) { return c.values[cubic ? key * 3 + 1 : key]; };
    const size_t keys = c.times.size();
    if (t <= c.times.front()) return value(0);
    if (t >= c.times.back()) return value(keys - 1);
    const size_t next = size_t(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin());
    const size_t key = next - 1;
    const float dt = c.times[next] - c.times[key];
    const float s = dt > 0.0f ? (t - c.times[key]) / dt : 0.0f;
    const bool rotation = c.path == AnimationChannel::Path::Rotation;
    switch (c.interpolation) {
        case Interpolation::Step: return value(key);
        case Interpolation::Linear: {
            if (!rotation) return glm::mix(value(key), value(next), s);
            const glm::quat q = glm::slerp(asQuat(value(key)), asQuat(value(next)), s);
            return {q.x, q.y, q.z, q.w};
        }
        case Interpolation::CubicSpline: {
            // glTF's Hermite spline: the out-tangent of this key and the
            // in-tangent of the next, scaled by the interval.
            const float s2 = s * s, s3 = s2 * s;
            glm::vec4 v = (2 * s3 - 3 * s2 + 1) * value(key) + (s3 - 2 * s2 + s) * dt * c.values[key * 3 + 2] +
                          (-2 * s3 + 3 * s2) * value(next) + (s3 - s2) * dt * c.values[next * 3];
            if (rotation && glm::length(v) > 0.0f) v = glm::normalize(v);
            return v;
        }
    }
    return value(key);
}

void updateWorldTransforms(Scene& scene) {
    // Parents before children: walk down from the roots (the loader has
    // rejected cycles and excessive depth).
    std::vector<int> stack;
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].parent == -1) stack.push_back(int(i));
    while (!stack.empty()) {
        Node& node = scene.nodes[size_t(stack.back())];
        stack.pop_back();
        node.world = node.parent == -1 ? node.local : scene.nodes[size_t(node.parent)].world * node.local;
        stack.insert(stack.end(), node.children.begin(), node.children.end());
    }
    // Instances made without a node (node -1) keep their transform.
    auto follow = [&](auto& instances) {
        for (auto& i : instances)
            if (i.node >= 0) i.world = scene.nodes[size_t(i.node)].world;
    };
    follow(scene.meshInstances);
    follow(scene.cameraInstances);
    follow(scene.lightInstances);
    scene.bounds = Bounds{};
    for (const MeshInstance& i : scene.meshInstances)
        for (const Primitive& p : scene.meshes[size_t(i.mesh)].primitives) scene.bounds.extend(p.bounds.transformed(i.world));
}

}  // namespace

void animateScene(Scene& scene, float seconds) {
    for (const Animation& animation : scene.animations) {
        const float t = animation.duration > 0.0f ? std::fmod(std::max(seconds, 0.0f), animation.duration) : 0.0f;
        for (const AnimationChannel& channel : animation.channels) {
            Node& node = scene.nodes[size_t(channel.node)];
            const glm::vec4 v = sample(channel, t);
            switch (channel.path) {
                case AnimationChannel::Path::Translation: node.translation = glm::vec3(v); break;
                case AnimationChannel::Path::Rotation: node.rotation = glm::normalize(asQuat(v)); break;
                case AnimationChannel::Path::Scale: node.scale = glm::vec3(v); break;
            }
            node.local = glm::translate(glm::mat4(1.0f), node.translation) * glm::mat4_cast(node.rotation) *
                         glm::scale(glm::mat4(1.0f), node.scale);
        }
    }
    updateWorldTransforms(scene);
}

}  // namespace engine
