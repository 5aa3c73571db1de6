#include "load/materials.h"

#include <cmath>
#include <limits>
#include <optional>

#include "load/gltf_values.h"

namespace engine::gltf {

namespace {

constexpr int kSupportedTexCoords = 2;  // Vertex has uv0 and uv1

// The KHR_texture_transform matrix T * R * S, for uv' = M * vec3(uv, 1).
glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale) {
    // KHR_texture_transform: rotation turns the UVs counter-clockwise, i.e.
    // u' = cos(r) u + sin(r) v, v' = -sin(r) u + cos(r) v (glm is column-major).
    const float c = std::cos(rotation);
    const float s = std::sin(rotation);
    const glm::mat3 translation(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset.x, offset.y, 1.0f);
    const glm::mat3 rotationMatrix(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat3 scaleMatrix(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
    return translation * rotationMatrix * scaleMatrix;
}

TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions, size_t textureCount,
                      Diagnostics& diag, const std::string& what) {
    TextureRef ref;
    ref.texture = checkIndex(index, textureCount, diag, what, "texture");
    if (!ref.present()) return ref;

    if (const tinygltf::Value* transform = findExtension(extensions, "KHR_texture_transform", diag, what)) {
        const std::string where = what + " KHR_texture_transform";
        const glm::vec2 offset = vec2Member(*transform, "offset", diag, where).value_or(glm::vec2(0.0f));
        const float rotation =
            toFloat(numberMember(*transform, "rotation", diag, where).value_or(0.0), diag, where + " rotation");
        const glm::vec2 scale = vec2Member(*transform, "scale", diag, where).value_or(glm::vec2(1.0f));
        ref.transform = textureTransform(offset, rotation, scale);
        texCoord = intMember(*transform, "texCoord", diag, where).value_or(texCoord);
    }
    if (texCoord < 0) diag.fail(what + " has a negative texCoord");
    if (texCoord >= kSupportedTexCoords) {
        diag.warn(what + " uses TEXCOORD_" + std::to_string(texCoord) +
                  "; only TEXCOORD_0 and TEXCOORD_1 are supported, using TEXCOORD_0");
        texCoord = 0;
    }
    ref.texCoord = texCoord;
    return ref;
}

AlphaMode alphaMode(const std::string& mode, const Diagnostics& diag, const std::string& what) {
    if (mode == "OPAQUE") return AlphaMode::Opaque;
    if (mode == "MASK") return AlphaMode::Mask;
    if (mode == "BLEND") return AlphaMode::Blend;
    diag.fail(what + " has an invalid alphaMode " + quoted(mode));
}

// A textureInfo inside an extension (tinygltf leaves those as JSON values):
// index, texCoord, KHR_texture_transform and, where `scale` is given, the
// normal texture's scale. Absent: no texture.
TextureRef extensionTexture(const tinygltf::Value& object, const std::string& key, size_t textureCount,
                            Diagnostics& diag, const std::string& what, float* scale = nullptr) {
    if (!object.Has(key)) return {};
    const std::string where = what + " " + key;
    const tinygltf::Value& info = object.Get(key);
    if (!info.IsObject()) diag.fail(where + " is not an object");
    const std::optional<int> index = intMember(info, "index", diag, where);
    if (!index) diag.fail(where + " has no index");
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions")) {
        const tinygltf::Value& map = info.Get("extensions");
        if (!map.IsObject()) diag.fail(where + " extensions is not an object");
        for (const std::string& name : map.Keys()) extensions[name] = map.Get(name);
    }
    if (scale) *scale = toFloat(numberMember(info, "scale", diag, where).value_or(1.0), diag, where + " scale");
    return textureRef(*index, intMember(info, "texCoord", diag, where).value_or(0), extensions, textureCount, diag,
                      where);
}

// A factor of an extension, from 0 to 1.
float unitFactor(const tinygltf::Value& object, const std::string& key, double fallback, const Diagnostics& diag,
                 const std::string& what) {
    const float value = toFloat(numberMember(object, key, diag, what).value_or(fallback), diag, what + " " + key);
    if (value < 0.0f || value > 1.0f) diag.fail(what + " " + key + " is " + formatNumber(value) + ", outside 0 to 1");
    return value;
}

// An extension's colour: 3 numbers from 0 to `max`.
glm::vec3 colourMember(const tinygltf::Value& object, const std::string& key, glm::vec3 fallback, float max,
                       const Diagnostics& diag, const std::string& what) {
    if (!object.Has(key)) return fallback;
    const std::string where = what + " " + key;
    const tinygltf::Value& colour = object.Get(key);
    if (!colour.IsArray() || colour.ArrayLen() != 3) diag.fail(where + " is not an array of 3 numbers");
    glm::vec3 out;
    for (int c = 0; c < 3; ++c) {
        const tinygltf::Value& v = colour.Get(c);
        if (!v.IsNumber()) diag.fail(where + " is not an array of 3 numbers");
        out[c] = toFloat(v.GetNumberAsDouble(), diag, where);
        if (out[c] < 0.0f) diag.fail(where + " is negative");
        if (out[c] > max) diag.fail(where + " is above " + formatNumber(max));
    }
    return out;
}

void readClearcoat(const tinygltf::ExtensionMap& extensions, size_t textureCount, Diagnostics& diag,
                   const std::string& what, Material& out) {
    const tinygltf::Value* clearcoat = findExtension(extensions, "KHR_materials_clearcoat", diag, what);
    if (!clearcoat) return;
    const std::string where = what + " KHR_materials_clearcoat";
    out.clearcoatFactor = unitFactor(*clearcoat, "clearcoatFactor", 0.0, diag, where);
    out.clearcoatRoughnessFactor = unitFactor(*clearcoat, "clearcoatRoughnessFactor", 0.0, diag, where);
    out.clearcoatTexture = extensionTexture(*clearcoat, "clearcoatTexture", textureCount, diag, where);
    out.clearcoatRoughnessTexture =
        extensionTexture(*clearcoat, "clearcoatRoughnessTexture", textureCount, diag, where);
    out.clearcoatNormalTexture =
        extensionTexture(*clearcoat, "clearcoatNormalTexture", textureCount, diag, where, &out.clearcoatNormalScale);
}

void readVolume(const tinygltf::ExtensionMap& extensions, size_t textureCount, Diagnostics& diag,
                const std::string& what, Material& out) {
    const tinygltf::Value* volume = findExtension(extensions, "KHR_materials_volume", diag, what);
    if (!volume) return;
    const std::string where = what + " KHR_materials_volume";
    out.thicknessFactor =
        toFloat(numberMember(*volume, "thicknessFactor", diag, where).value_or(0.0), diag, where + " thicknessFactor");
    if (out.thicknessFactor < 0.0f) diag.fail(where + " thicknessFactor is negative");
    out.thicknessTexture = extensionTexture(*volume, "thicknessTexture", textureCount, diag, where);
    if (const std::optional<double> distance = numberMember(*volume, "attenuationDistance", diag, where)) {
        out.attenuationDistance = toFloat(*distance, diag, where + " attenuationDistance");
        if (!(out.attenuationDistance > 0.0f)) diag.fail(where + " attenuationDistance is not positive");
    }
    out.attenuationColor = colourMember(*volume, "attenuationColor", glm::vec3(1.0f), 1.0f, diag, where);
    if (out.transmissionFactor == 0.0f)
        diag.warn(where + " is on a material without transmission, which has no volume to show");
}

// extras: {"heightTexture": {"index": N, "texCoord": 0, "strength": 2}}: a
// bump map for materials authored from height maps alone.
void readHeightTexture(const tinygltf::Value& extras, size_t textureCount, Diagnostics& diag, const std::string& what,
                       Material& out) {
    if (!extras.IsObject() || !extras.Has("heightTexture")) return;
    const std::string where = what + " extras.heightTexture";
    const tinygltf::Value& height = extras.Get("heightTexture");
    if (!height.IsObject()) diag.fail(where + " is not an object");
    const std::optional<int> index = intMember(height, "index", diag, where);
    if (!index) diag.fail(where + " has no index");
    out.heightTexture = textureRef(*index, intMember(height, "texCoord", diag, where).value_or(0), {}, textureCount,
                                   diag, where);
    out.heightStrength = toFloat(numberMember(height, "strength", diag, where).value_or(2.0), diag, where + " strength");
    if (out.normalTexture.present()) {
        diag.warn(what + " has both a normalTexture and a heightTexture; the normalTexture is used");
        out.heightTexture = TextureRef{};
    }
}

// KHR_materials_unlit, KHR_materials_ior, KHR_materials_specular and
// KHR_materials_transmission.
void readMaterialExtensions(const tinygltf::ExtensionMap& extensions, size_t textureCount, Diagnostics& diag,
                            const std::string& what, Material& out) {
    out.unlit = findExtension(extensions, "KHR_materials_unlit", diag, what) != nullptr;
    if (const tinygltf::Value* ior = findExtension(extensions, "KHR_materials_ior", diag, what)) {
        const std::string where = what + " KHR_materials_ior";
        out.ior = toFloat(numberMember(*ior, "ior", diag, where).value_or(1.5), diag, where);
        // 0 is glTF's "infinitely dense": f0 = 1, as the formula gives.
        if (out.ior != 0.0f && out.ior < 1.0f) diag.fail(where + " is " + formatNumber(out.ior) + ", below 1");
    }
    if (const tinygltf::Value* specular = findExtension(extensions, "KHR_materials_specular", diag, what)) {
        const std::string where = what + " KHR_materials_specular";
        out.specularFactor =
            toFloat(numberMember(*specular, "specularFactor", diag, where).value_or(1.0), diag, where + " specularFactor");
        if (out.specularFactor < 0.0f || out.specularFactor > 1.0f)
            diag.fail(where + " specularFactor is " + formatNumber(out.specularFactor) + ", outside 0 to 1");
        out.specularColorFactor = colourMember(*specular, "specularColorFactor", glm::vec3(1.0f),
                                               std::numeric_limits<float>::infinity(), diag, where);
        out.specularTexture = extensionTexture(*specular, "specularTexture", textureCount, diag, where);
        out.specularColorTexture = extensionTexture(*specular, "specularColorTexture", textureCount, diag, where);
    }
    if (const tinygltf::Value* transmission = findExtension(extensions, "KHR_materials_transmission", diag, what)) {
        const std::string where = what + " KHR_materials_transmission";
        out.transmissionFactor = toFloat(numberMember(*transmission, "transmissionFactor", diag, where).value_or(0.0),
                                         diag, where + " transmissionFactor");
        if (out.transmissionFactor < 0.0f || out.transmissionFactor > 1.0f)
            diag.fail(where + " transmissionFactor is " + formatNumber(out.transmissionFactor) + ", outside 0 to 1");
        out.transmissionTexture = extensionTexture(*transmission, "transmissionTexture", textureCount, diag, where);
    }
}

Material convertMaterial(const tinygltf::Material& in, size_t textureCount, Diagnostics& diag,
                         const std::string& what) {
    Material out;
    out.name = in.name;
    const tinygltf::PbrMetallicRoughness& pbr = in.pbrMetallicRoughness;
    out.baseColorFactor = toVec4(pbr.baseColorFactor, glm::vec4(1.0f), diag, what + " baseColorFactor");
    out.baseColorTexture = textureRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                      pbr.baseColorTexture.extensions, textureCount, diag, what + " baseColorTexture");
    out.metallicFactor = toFloat(pbr.metallicFactor, diag, what + " metallicFactor");
    out.roughnessFactor = toFloat(pbr.roughnessFactor, diag, what + " roughnessFactor");
    out.metallicRoughnessTexture =
        textureRef(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                   pbr.metallicRoughnessTexture.extensions, textureCount, diag, what + " metallicRoughnessTexture");

    out.normalTexture = textureRef(in.normalTexture.index, in.normalTexture.texCoord, in.normalTexture.extensions,
                                   textureCount, diag, what + " normalTexture");
    out.normalScale = toFloat(in.normalTexture.scale, diag, what + " normalTexture scale");
    out.occlusionTexture = textureRef(in.occlusionTexture.index, in.occlusionTexture.texCoord,
                                      in.occlusionTexture.extensions, textureCount, diag, what + " occlusionTexture");
    out.occlusionStrength = toFloat(in.occlusionTexture.strength, diag, what + " occlusionTexture strength");
    out.emissiveTexture = textureRef(in.emissiveTexture.index, in.emissiveTexture.texCoord,
                                     in.emissiveTexture.extensions, textureCount, diag, what + " emissiveTexture");
    out.emissiveFactor = toVec3(in.emissiveFactor, glm::vec3(0.0f), diag, what + " emissiveFactor");

    if (const tinygltf::Value* strength = findExtension(in.extensions, "KHR_materials_emissive_strength", diag, what)) {
        const std::string where = what + " KHR_materials_emissive_strength";
        out.emissiveStrength =
            toFloat(numberMember(*strength, "emissiveStrength", diag, where).value_or(1.0), diag, where);
        if (out.emissiveStrength < 0.0f) diag.fail(where + " is negative");
    }

    readMaterialExtensions(in.extensions, textureCount, diag, what, out);
    readClearcoat(in.extensions, textureCount, diag, what, out);
    readVolume(in.extensions, textureCount, diag, what, out);
    readHeightTexture(in.extras, textureCount, diag, what, out);
    if (in.extras.IsObject() && in.extras.Has("reflective")) {
        const tinygltf::Value& reflective = in.extras.Get("reflective");
        if (!reflective.IsBool()) diag.fail(what + " extras.reflective is not true or false");
        out.reflective = reflective.Get<bool>();
    }

    out.alphaMode = alphaMode(in.alphaMode, diag, what);
    out.alphaCutoff = toFloat(in.alphaCutoff, diag, what + " alphaCutoff");
    if (out.alphaCutoff < 0.0f) diag.fail(what + " has a negative alphaCutoff");
    out.doubleSided = in.doubleSided;
    return out;
}

}  // namespace

void buildMaterials(const tinygltf::Model& model, Diagnostics& diag, Scene& scene) {
    scene.materials.reserve(model.materials.size());
    for (size_t i = 0; i < model.materials.size(); ++i) {
        Material material = convertMaterial(model.materials[i], scene.textures.size(), diag,
                                            describe("material", i, model.materials[i].name));
        // A texture without an image samples as no texture at all.
        for (TextureRef* ref : {&material.baseColorTexture, &material.metallicRoughnessTexture,
                                &material.normalTexture, &material.heightTexture, &material.occlusionTexture,
                                &material.emissiveTexture, &material.clearcoatTexture,
                                &material.clearcoatRoughnessTexture, &material.clearcoatNormalTexture,
                                &material.thicknessTexture, &material.specularTexture,
                                &material.specularColorTexture, &material.transmissionTexture})
            if (ref->present() && scene.textures[size_t(ref->texture)].image < 0) *ref = TextureRef{};
        scene.materials.push_back(std::move(material));
    }
}

}  // namespace engine::gltf
