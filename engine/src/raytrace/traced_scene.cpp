#include "raytrace/traced_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>

#include "raytrace/traced_textures.h"
#include "reflect/base/error.h"
#include "upload/material_model.h"

namespace engine::trace {
namespace {

// As deform_pass.cpp's: a singular joint flattens normals.
glm::mat3 jointNormalMatrix(const glm::mat4& joint) {
    const glm::mat3 m(joint);
    if (std::abs(glm::determinant(m)) < 1e-30f) return m;
    return glm::inverseTranspose(m);
}

// shaders/include/deform.glsl on the CPU: morph targets, then the skin.
void deform(const Scene& scene, const MeshInstance& instance, const Primitive& primitive, uint32_t v, Vertex& vertex) {
    glm::vec3 position = vertex.position, normal = vertex.normal, tangent(vertex.tangent);
    const uint32_t targets = std::min<uint32_t>(primitive.morphTargets, uint32_t(instance.morphWeights.size()));
    for (uint32_t t = 0; t < targets; ++t) {
        const float w = instance.morphWeights[t];
        const size_t at = primitive.firstMorphDelta + size_t(t) * primitive.vertexCount + v;
        if (w == 0.0f || at >= scene.morphDeltas.size()) continue;
        const MorphDelta& d = scene.morphDeltas[at];
        position += w * glm::vec3(d.position);
        normal += w * glm::vec3(d.normal);
        tangent += w * glm::vec3(d.tangent);
    }
    const size_t influenceAt = size_t(primitive.firstInfluence) + v;
    if (!instance.jointMatrices.empty() && primitive.skinnable() && influenceAt < scene.skinInfluences.size()) {
        const SkinInfluences& influence = scene.skinInfluences[influenceAt];
        glm::mat4 skin(0.0f);
        glm::mat3 normalSkin(0.0f);
        for (int set = 0; set < 2; ++set)
            for (int c = 0; c < 4; ++c) {
                const float w = influence.weights[set][c];
                const uint32_t joint = influence.joints[set][c];
                if (w == 0.0f || joint >= instance.jointMatrices.size()) continue;
                skin += w * instance.jointMatrices[joint];
                normalSkin += w * jointNormalMatrix(instance.jointMatrices[joint]);
            }
        position = glm::vec3(skin * glm::vec4(position, 1.0f));
        normal = normalSkin * normal;
        tangent = glm::mat3(skin) * tangent;
    }
    if (glm::dot(normal, normal) > 1e-20f) normal = glm::normalize(normal);
    if (glm::dot(tangent, tangent) > 1e-20f) tangent = glm::normalize(tangent);
    vertex.position = position;
    vertex.normal = normal;
    vertex.tangent = glm::vec4(tangent, vertex.tangent.w);
}

// As the mesh vertex shader's fallback for surfaces without a tangent.
glm::vec3 perpendicular(const glm::vec3& n) {
    const glm::vec3 t = glm::cross(glm::vec3(0, 1, 0), n);
    return glm::dot(t, t) > 3e-4f ? glm::normalize(t) : glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
}

// shaders/include/mesh_vertex.glsl: the vertex in world space, its frame orthonormal.
Vertex toWorld(const Vertex& in, const glm::mat4& model, const glm::mat3& normalMatrix, float determinantSign) {
    Vertex out = in;
    out.position = glm::vec3(model * glm::vec4(in.position, 1.0f));
    glm::vec3 n = normalMatrix * in.normal;
    n = glm::dot(n, n) > 1e-20f ? glm::normalize(n) : glm::vec3(0, 0, 1);
    glm::vec3 t = glm::mat3(model) * glm::vec3(in.tangent);
    t -= n * glm::dot(n, t);
    t = in.tangent.w != 0.0f && glm::dot(t, t) > 1e-20f ? glm::normalize(t) : perpendicular(n);
    out.normal = n;
    out.tangent = glm::vec4(t, (in.tangent.w < 0.0f ? -1.0f : 1.0f) * determinantSign);
    return out;
}

const TracedPrimitive& primitiveOf(const RTCFilterFunctionNArguments* args) {
    return *static_cast<const TracedPrimitive*>(args->geometryUserPtr);
}

// The triangle's unit normal by its world-space winding, turned to the front
// side (counter-clockwise seen from the front, glTF's; a mirroring model
// matrix turns the winding round).
glm::vec3 frontNormal(const TracedPrimitive& p, uint32_t triangle) {
    const glm::vec3& a = p.vertices[p.indices[3 * triangle]].position;
    const glm::vec3& b = p.vertices[p.indices[3 * triangle + 1]].position;
    const glm::vec3& c = p.vertices[p.indices[3 * triangle + 2]].position;
    const glm::vec3 n = glm::cross(b - a, c - a) * p.determinantSign;
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

template <typename T>
T interpolate(const TracedPrimitive& p, uint32_t triangle, float u, float v, T Vertex::*member) {
    const Vertex& a = p.vertices[p.indices[3 * triangle]];
    const Vertex& b = p.vertices[p.indices[3 * triangle + 1]];
    const Vertex& c = p.vertices[p.indices[3 * triangle + 2]];
    return (1.0f - u - v) * a.*member + u * b.*member + v * c.*member;
}

void acceptHit(const RTCFilterFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) return;
    const auto* context = reinterpret_cast<const TraceContext*>(args->context);
    const TracedPrimitive& p = primitiveOf(args);
    const uint32_t triangle = RTCHitN_primID(args->hit, 1, 0);
    const glm::vec3 direction(RTCRayN_dir_x(args->ray, 1, 0), RTCRayN_dir_y(args->ray, 1, 0),
                              RTCRayN_dir_z(args->ray, 1, 0));
    if (!p.material->doubleSided && !context->backFaces && glm::dot(frontNormal(p, triangle), direction) >= 0.0f) {
        args->valid[0] = 0;
        return;
    }
    if (p.material->alphaMode == AlphaMode::Mask) {
        const float u = RTCHitN_u(args->hit, 1, 0), v = RTCHitN_v(args->hit, 1, 0);
        const float alpha =
            baseAlpha(*context->scene, p, interpolate(p, triangle, u, v, &Vertex::uv0),
                      interpolate(p, triangle, u, v, &Vertex::uv1), interpolate(p, triangle, u, v, &Vertex::color).a);
        if (alpha < p.material->alphaCutoff) args->valid[0] = 0;
    }
}

}  // namespace

float baseAlpha(const Scene& scene, const TracedPrimitive& p, glm::vec2 uv0, glm::vec2 uv1, float colorAlpha) {
    float alpha = p.material->baseColorFactor.a * colorAlpha;
    const TextureRef& ref = p.material->baseColorTexture;
    if (ref.present()) {
        const glm::vec3 uv = p.material->baseColorTexture.transform * glm::vec3(ref.texCoord == 1 ? uv1 : uv0, 1.0f);
        alpha *= sampleTexture(scene, scene.textures[size_t(ref.texture)], glm::vec2(uv), true).a;
    }
    return alpha;
}

TracedScene::TracedScene(const Scene& scene) : scene_(scene) {
    for (const MeshInstance& instance : scene.meshInstances) {
        const Mesh& mesh = scene.meshes[size_t(instance.mesh)];
        const float determinant = glm::determinant(glm::mat3(instance.world));
        const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(instance.world));
        for (Primitive primitive : mesh.primitives) {
            if (primitive.indexCount < 3 ||
                primitive.firstIndex + uint64_t(primitive.indexCount) > scene.indices.size())
                continue;
            if (primitive.vertexCount == 0) {
                // A scene built by hand may leave the range to its indices (they are absolute).
                const auto first = scene.indices.begin() + primitive.firstIndex;
                const auto [lo, hi] = std::minmax_element(first, first + primitive.indexCount);
                primitive.firstVertex = *lo;
                primitive.vertexCount = *hi - *lo + 1;
            }
            if (primitive.firstVertex + uint64_t(primitive.vertexCount) > scene.vertices.size()) continue;
            TracedPrimitive traced;
            traced.material =
                primitive.material >= 0 ? &scene.materials[size_t(primitive.material)] : &scene.defaultMaterial;
            traced.uniforms = packMaterial(*traced.material);
            traced.determinantSign = determinant < 0.0f ? -1.0f : 1.0f;
            traced.modelScale = glm::length(glm::vec3(instance.world[0]));
            traced.vertices.reserve(primitive.vertexCount);
            for (uint32_t v = 0; v < primitive.vertexCount; ++v) {
                Vertex vertex = scene.vertices[primitive.firstVertex + v];
                if (instance.deformed()) deform(scene, instance, primitive, v, vertex);
                traced.vertices.push_back(toWorld(vertex, instance.world, normalMatrix, traced.determinantSign));
            }
            traced.indices.reserve(primitive.indexCount / 3 * 3);
            for (uint32_t i = 0; i + 2 < primitive.indexCount; i += 3) {
                uint32_t corners[3];
                bool inside = true;
                for (uint32_t k = 0; k < 3; ++k) {
                    corners[k] = scene.indices[primitive.firstIndex + i + k] - primitive.firstVertex;
                    inside = inside && corners[k] < primitive.vertexCount;
                }
                if (inside) traced.indices.insert(traced.indices.end(), corners, corners + 3);
            }
            if (traced.indices.empty()) continue;
            primitives_.push_back(std::move(traced));
        }
    }

    device_.reset(rtcNewDevice(nullptr));
    if (!device_)
        throw Error("Embree could not make a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
    if (!rtcGetDeviceProperty(device_.get(), RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) ||
        rtcGetDeviceProperty(device_.get(), RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED))
        throw Error(
            "this Embree has no intersection filters, or culls back faces itself: it cannot trace the reference");
    embreeScene_.reset(rtcNewScene(device_.get()));
    for (uint32_t id = 0; id < primitives_.size(); ++id) {
        TracedPrimitive& p = primitives_[id];
        RTCGeometry geometry = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree reads vertices 16 bytes at a time: one float of padding each.
        auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 4 * sizeof(float), p.vertices.size()));
        for (size_t v = 0; v < p.vertices.size(); ++v) {
            positions[4 * v] = p.vertices[v].position.x;
            positions[4 * v + 1] = p.vertices[v].position.y;
            positions[4 * v + 2] = p.vertices[v].position.z;
            positions[4 * v + 3] = 0.0f;
        }
        auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), p.indices.size() / 3));
        if (!positions || !triangles) {
            rtcReleaseGeometry(geometry);
            throw Error("Embree could not hold a primitive of " + std::to_string(p.vertices.size()) + " vertices");
        }
        std::copy(p.indices.begin(), p.indices.end(), triangles);
        rtcSetGeometryUserData(geometry, &p);
        rtcSetGeometryIntersectFilterFunction(geometry, acceptHit);
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(embreeScene_.get(), geometry, id);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(embreeScene_.get());
    if (const RTCError error = rtcGetDeviceError(device_.get()); error != RTC_ERROR_NONE)
        throw Error("Embree could not build the scene (error " + std::to_string(int(error)) + ")");
}

TracedScene::~TracedScene() = default;

bool TracedScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, bool backFaces,
                            HitPoint& hit) const {
    TraceContext context;
    rtcInitIntersectContext(&context.embree);
    context.scene = &scene_;
    context.backFaces = backFaces;
    RTCRayHit rayHit{};
    rayHit.ray.org_x = origin.x;
    rayHit.ray.org_y = origin.y;
    rayHit.ray.org_z = origin.z;
    rayHit.ray.dir_x = direction.x;
    rayHit.ray.dir_y = direction.y;
    rayHit.ray.dir_z = direction.z;
    rayHit.ray.tnear = tnear;
    rayHit.ray.tfar = std::numeric_limits<float>::infinity();
    rayHit.ray.mask = 0xffffffffu;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(embreeScene_.get(), &context.embree, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;

    const TracedPrimitive& p = primitives_[rayHit.hit.geomID];
    const uint32_t triangle = rayHit.hit.primID;
    const float u = rayHit.hit.u, v = rayHit.hit.v;
    hit.primitive = &p;
    hit.distance = rayHit.ray.tfar;
    hit.position = origin + direction * rayHit.ray.tfar;
    const glm::vec3 n = interpolate(p, triangle, u, v, &Vertex::normal);
    hit.normal = glm::dot(n, n) > 1e-20f ? glm::normalize(n) : frontNormal(p, triangle);
    hit.tangent = interpolate(p, triangle, u, v, &Vertex::tangent);  // w's sign: the handedness, as interpolated
    hit.uv0 = interpolate(p, triangle, u, v, &Vertex::uv0);
    hit.uv1 = interpolate(p, triangle, u, v, &Vertex::uv1);
    hit.color = interpolate(p, triangle, u, v, &Vertex::color);
    hit.faceNormal = frontNormal(p, triangle);
    hit.frontFacing = glm::dot(hit.faceNormal, direction) < 0.0f;
    return true;
}

}  // namespace engine::trace
