#include "load/nodes.h"

#include <cmath>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "load/gltf_values.h"

namespace engine::gltf {

namespace {

// Fills the node's rest pose and returns its local matrix.
glm::mat4 localTransform(const tinygltf::Node& node, const Diagnostics& diag, const std::string& what, Node& out) {
    out.hasMatrix = !node.matrix.empty();
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            diag.fail(what + " has a matrix of " + std::to_string(node.matrix.size()) + " numbers, expected 16");
        glm::mat4 m;
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row)
                m[column][row] = toFloat(node.matrix[static_cast<size_t>(column * 4 + row)], diag, what + " matrix");
        return m;
    }
    const glm::vec3 translation = toVec3(node.translation, glm::vec3(0.0f), diag, what + " translation");
    const glm::vec4 rotation = toVec4(node.rotation, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), diag, what + " rotation");
    const glm::vec3 scale = toVec3(node.scale, glm::vec3(1.0f), diag, what + " scale");
    // glTF requires unit quaternions; exporters round, so normalize.
    const float length = glm::length(rotation);
    if (!std::isfinite(length) || length == 0.0f) diag.fail(what + " has a zero rotation quaternion");
    const glm::vec4 unit = rotation / length;
    const glm::quat q(unit.w, unit.x, unit.y, unit.z);  // glm takes w first, glTF stores it last
    out.translation = translation;
    out.rotation = q;
    out.scale = scale;
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), scale);
}

int nodeLight(const tinygltf::Node& node, size_t lightCount, const Diagnostics& diag, const std::string& what) {
    const tinygltf::Value* extension = findExtension(node.extensions, "KHR_lights_punctual", diag, what);
    if (extension == nullptr) return -1;
    const std::optional<int> light = intMember(*extension, "light", diag, what + " KHR_lights_punctual");
    if (!light) diag.fail(what + " KHR_lights_punctual names no light");
    return static_cast<int>(requireIndex(*light, lightCount, diag, what, "light"));
}

bool isFinite(const glm::mat4& m) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            if (!std::isfinite(m[column][row])) return false;
    return true;
}

std::optional<Bounds> probeBox(const tinygltf::Value& extras, const Diagnostics& diag, const std::string& what) {
    if (!extras.IsObject() || !extras.Has("probeBox")) return std::nullopt;
    const std::string where = what + " extras.probeBox";
    const tinygltf::Value& box = extras.Get("probeBox");
    if (!box.IsObject()) diag.fail(where + " is not an object");
    const std::optional<glm::vec3> min = vec3Member(box, "min", diag, where);
    const std::optional<glm::vec3> max = vec3Member(box, "max", diag, where);
    if (!min || !max) diag.fail(where + " needs both min and max");
    if (glm::any(glm::greaterThanEqual(*min, *max))) diag.fail(where + ": min is not below max on every axis");
    // Beyond this, the shaders' arithmetic on it would overflow.
    constexpr float kLargest = 1e18f;
    if (glm::any(glm::greaterThan(glm::max(glm::abs(*min), glm::abs(*max)), glm::vec3(kLargest))))
        diag.fail(where + " reaches beyond 1e18");
    return Bounds{*min, *max};
}

class NodeGraph {
public:
    NodeGraph(const tinygltf::Model& model, const Diagnostics& diag, Scene& scene)
        : model_(model), diag_(diag), nodes_(scene.nodes) {}

    std::string name(size_t i) const { return describe("node", i, model_.nodes[i].name); }

    void convertNodes(const Scene& scene) {
        nodes_.resize(model_.nodes.size());
        for (size_t i = 0; i < model_.nodes.size(); ++i) {
            const tinygltf::Node& in = model_.nodes[i];
            Node& out = nodes_[i];
            const std::string what = name(i);
            out.name = in.name;
            out.local = localTransform(in, diag_, what, out);
            out.mesh = checkIndex(in.mesh, scene.meshes.size(), diag_, what, "mesh");
            out.skin = checkIndex(in.skin, scene.skins.size(), diag_, what, "skin");
            if (out.skin >= 0) checkSkinnedMesh(out, scene, what);
            out.weights = morphWeights(in, out.mesh >= 0 ? &scene.meshes[size_t(out.mesh)] : nullptr, what);
            out.camera = checkIndex(in.camera, scene.cameras.size(), diag_, what, "camera");
            out.light = nodeLight(in, scene.lights.size(), diag_, what);
            out.probeBox = probeBox(in.extras, diag_, what);
            linkChildren(i);
        }
    }

    // World transforms, walking down from every root with an explicit stack.
    void computeWorld(int maxDepth) {
        std::vector<bool> reached(nodes_.size(), false);
        std::vector<std::pair<size_t, int>> stack;
        for (size_t i = 0; i < nodes_.size(); ++i)
            if (nodes_[i].parent == -1) stack.emplace_back(i, 1);
        while (!stack.empty()) {
            const auto [i, depth] = stack.back();
            stack.pop_back();
            if (depth > maxDepth)
                diag_.fail(name(i) + " is " + std::to_string(depth) +
                           " levels deep in the node hierarchy, more than the " + std::to_string(maxDepth) +
                           " allowed");
            Node& node = nodes_[i];
            node.world = node.parent == -1 ? node.local : nodes_[static_cast<size_t>(node.parent)].world * node.local;
            if (!isFinite(node.world)) diag_.fail(name(i) + " has a world transform that is not finite");
            reached[i] = true;
            for (int child : node.children) stack.emplace_back(static_cast<size_t>(child), depth + 1);
        }
        for (size_t i = 0; i < nodes_.size(); ++i)
            if (!reached[i]) failCycle(i);
    }

    // The roots of the scene to display: `requested`, else glTF's `scene`,
    // else scene 0, else (a file without scenes) every root node.
    std::vector<int> sceneRoots(std::optional<int> requested) const {
        std::vector<int> roots;
        if (model_.scenes.empty() && !requested) {
            for (size_t i = 0; i < nodes_.size(); ++i)
                if (nodes_[i].parent == -1) roots.push_back(static_cast<int>(i));
            return roots;
        }
        const int chosenIndex = requested ? *requested : model_.defaultScene == -1 ? 0 : model_.defaultScene;
        if (chosenIndex < 0 || static_cast<size_t>(chosenIndex) >= model_.scenes.size())
            diag_.fail(std::string(requested ? "has no scene " : "the default scene ") + std::to_string(chosenIndex) +
                       (requested ? "" : " is out of range") + " (the file has " + std::to_string(model_.scenes.size()) +
                       (model_.scenes.size() == 1 ? " scene)" : " scenes)"));
        const auto index = static_cast<size_t>(chosenIndex);
        const tinygltf::Scene& chosen = model_.scenes[index];
        const std::string what = describe("scene", index, chosen.name);
        std::vector<bool> listed(nodes_.size(), false);
        for (int root : chosen.nodes) {
            const size_t r = requireIndex(root, nodes_.size(), diag_, what, "node");
            if (nodes_[r].parent != -1)
                diag_.fail(what + " lists " + name(r) + ", which is not a root node (its parent is " +
                           name(static_cast<size_t>(nodes_[r].parent)) + ")");
            if (listed[r]) diag_.fail(what + " lists " + name(r) + " twice");
            listed[r] = true;
            roots.push_back(root);
        }
        return roots;
    }

    // Marks the nodes under `roots`, the roots included.
    std::vector<bool> reachableFrom(const std::vector<int>& roots) const {
        std::vector<bool> reachable(nodes_.size(), false);
        std::vector<int> stack(roots);
        while (!stack.empty()) {
            const auto i = static_cast<size_t>(stack.back());
            stack.pop_back();
            reachable[i] = true;
            stack.insert(stack.end(), nodes_[i].children.begin(), nodes_[i].children.end());
        }
        return reachable;
    }

private:
    // glTF: a skin belongs to a node with a mesh, whose joint indices it must cover.
    void checkSkinnedMesh(const Node& node, const Scene& scene, const std::string& what) const {
        if (node.mesh < 0) diag_.fail(what + " has a skin but no mesh");
        const Skin& skin = scene.skins[size_t(node.skin)];
        const Mesh& mesh = scene.meshes[size_t(node.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p)
            if (!mesh.primitives[p].skinnable())
                diag_.fail(what + " has a skin, but primitive " + std::to_string(p) + " of mesh " +
                           std::to_string(node.mesh) + " has no JOINTS_0 and WEIGHTS_0");
            else if (mesh.primitives[p].jointBounds.size() > skin.joints.size())
                diag_.fail(what + " skins mesh " + std::to_string(node.mesh) + ", whose primitive " + std::to_string(p) +
                           " uses joint " + std::to_string(mesh.primitives[p].jointBounds.size() - 1) + " of skin " +
                           std::to_string(node.skin) + ", which has " + std::to_string(skin.joints.size()) + " joints");
    }

    // node.weights override the mesh's default weights, one per morph target.
    std::vector<float> morphWeights(const tinygltf::Node& node, const Mesh* mesh, const std::string& what) const {
        if (node.weights.empty()) return mesh ? mesh->weights : std::vector<float>{};
        if (!mesh || node.weights.size() != mesh->weights.size())
            diag_.fail(what + " has " + std::to_string(node.weights.size()) + " weights, but its mesh has " +
                       std::to_string(mesh ? mesh->weights.size() : 0) + " morph targets");
        std::vector<float> weights;
        for (double w : node.weights) weights.push_back(toFloat(w, diag_, what + " weights"));
        return weights;
    }

    void linkChildren(size_t parent) {
        const std::vector<int>& children = model_.nodes[parent].children;
        nodes_[parent].children.reserve(children.size());
        for (int child : children) {
            const size_t c = requireIndex(child, nodes_.size(), diag_, name(parent), "child node");
            if (c == parent) diag_.fail(name(parent) + " is its own child, a cycle in the node hierarchy");
            Node& node = nodes_[c];
            if (node.parent == static_cast<int>(parent))
                diag_.fail(name(parent) + " lists " + name(c) + " twice as a child");
            if (node.parent != -1)
                diag_.fail(name(c) + " has two parents, " + name(static_cast<size_t>(node.parent)) + " and " +
                           name(parent));
            node.parent = static_cast<int>(parent);
            nodes_[parent].children.push_back(child);
        }
    }

    // A node no root reaches has, with one parent per node, a cycle above it:
    // climb until a node repeats.
    [[noreturn]] void failCycle(size_t start) const {
        std::vector<bool> seen(nodes_.size(), false);
        size_t i = start;
        while (!seen[i]) {
            seen[i] = true;
            i = static_cast<size_t>(nodes_[i].parent);
        }
        diag_.fail("the node hierarchy has a cycle: " + name(i) + " is its own ancestor");
    }

    const tinygltf::Model& model_;
    const Diagnostics& diag_;
    std::vector<Node>& nodes_;
};

}  // namespace

void buildNodes(const tinygltf::Model& model, const LoadOptions& options, const Diagnostics& diag, Scene& scene) {
    NodeGraph graph(model, diag, scene);
    graph.convertNodes(scene);
    graph.computeWorld(options.maxNodeDepth);
    const std::vector<bool> reachable = graph.reachableFrom(graph.sceneRoots(options.scene));

    // Each skinned instance poses every joint of its skin, each frame.
    constexpr size_t kMaxPosedJoints = size_t{1} << 16;
    size_t posedJoints = 0;
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        if (!reachable[i]) continue;
        const Node& node = scene.nodes[i];
        const int index = static_cast<int>(i);
        if (node.mesh >= 0 && node.skin >= 0) {
            posedJoints += scene.skins[size_t(node.skin)].joints.size();
            if (posedJoints > kMaxPosedJoints)
                diag.fail("the scene's skinned instances pose more than " + std::to_string(kMaxPosedJoints) +
                          " joints, the most the loader accepts");
        }
        if (node.mesh >= 0) {
            scene.meshInstances.push_back({index, node.mesh, node.world});
            for (const Primitive& primitive : scene.meshes[static_cast<size_t>(node.mesh)].primitives)
                scene.bounds.extend(primitive.bounds.transformed(node.world));
        }
        if (node.camera >= 0) scene.cameraInstances.push_back({index, node.camera, node.world});
        if (node.light >= 0) scene.lightInstances.push_back({index, node.light, node.world});
    }
}

}  // namespace engine::gltf
