#include "gltf_writer.h"

#include <algorithm>
#include <charconv>
#include <utility>

namespace gltf {
namespace {

std::string base64(const std::vector<uint8_t>& bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t chunk = (uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? uint32_t{bytes[i + 1]} << 8 : 0) |
                               (i + 2 < bytes.size() ? uint32_t{bytes[i + 2]} : 0);
        out += kAlphabet[(chunk >> 18) & 63];
        out += kAlphabet[(chunk >> 12) & 63];
        out += i + 1 < bytes.size() ? kAlphabet[(chunk >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=';
    }
    return out;
}

void putLittleEndian32(std::vector<uint8_t>& out, uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

}  // namespace

std::string dataUri(const std::vector<uint8_t>& bytes, const std::string& mime) {
    return "data:" + mime + ";base64," + base64(bytes);
}

std::string array(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
    return "[" + out + "]";
}

std::string number(double value) {
    char text[32];
    // The shortest text that reads back as `value`.
    std::string out(text, std::to_chars(text, text + sizeof text, value).ptr);
    if (out.find_first_of(".e") == std::string::npos) out += ".0";
    return out;
}

size_t BufferBuilder::appendBytes(const void* data, size_t size, size_t alignment) {
    while (bytes_.size() % std::max<size_t>(alignment, 4) != 0) bytes_.push_back(0);
    const size_t offset = bytes_.size();
    const auto* first = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), first, first + size);
    return offset;
}

int GltfBuilder::addView(size_t byteOffset, size_t byteLength, size_t byteStride, const std::string& extra) {
    std::string view =
        R"({"buffer":0,"byteOffset":)" + std::to_string(byteOffset) + R"(,"byteLength":)" + std::to_string(byteLength);
    if (byteStride != 0) view += R"(,"byteStride":)" + std::to_string(byteStride);
    if (!extra.empty()) view += "," + extra;
    bufferViews.push_back(view + "}");
    return static_cast<int>(bufferViews.size()) - 1;
}

int GltfBuilder::addAccessorJson(int view, int componentType, size_t count, const std::string& type, bool normalized,
                                 const std::string& extra) {
    std::string accessor = "{";
    if (view >= 0) accessor += R"("bufferView":)" + std::to_string(view) + ",";
    accessor += R"("componentType":)" + std::to_string(componentType) + R"(,"count":)" + std::to_string(count) +
                R"(,"type":")" + type + "\"";
    if (normalized) accessor += R"(,"normalized":true)";
    if (!extra.empty()) accessor += "," + extra;
    accessors.push_back(accessor + "}");
    return static_cast<int>(accessors.size()) - 1;
}

int GltfBuilder::addMesh(const std::string& attributes, const std::string& extra) {
    std::string primitive = R"({"attributes":{)" + attributes + "}";
    if (!extra.empty()) primitive += "," + extra;
    meshes.push_back(R"({"primitives":[)" + primitive + "}]}");
    return static_cast<int>(meshes.size()) - 1;
}

size_t GltfBuilder::components(const std::string& type) {
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT4") return 16;
    return 1;
}

std::string GltfBuilder::json() const {
    const std::string uri = dataUri(bin.bytes());
    return document(&uri);
}

std::string GltfBuilder::json(const std::string& bufferUri) const { return document(&bufferUri); }

std::string GltfBuilder::glbJson() const { return document(nullptr); }

std::string GltfBuilder::document(const std::string* bufferUri) const {
    std::string out = R"({"asset":)" + asset;
    if (!bin.bytes().empty()) {
        out += R"(,"buffers":[{"byteLength":)" + std::to_string(bin.bytes().size());
        if (!bufferName.empty()) out += R"(,"name":")" + bufferName + "\"";
        if (bufferUri) out += R"(,"uri":")" + *bufferUri + "\"";
        out += "}";
        for (const std::string& buffer : moreBuffers) out += "," + buffer;
        out += "]";
    }
    const std::pair<const char*, const std::vector<std::string>*> arrays[] = {
        {"bufferViews", &bufferViews}, {"accessors", &accessors}, {"meshes", &meshes},        {"materials", &materials},
        {"textures", &textures},       {"images", &images},       {"samplers", &samplers},    {"nodes", &nodes},
        {"scenes", &scenes},           {"cameras", &cameras},     {"animations", &animations},
        {"skins", &skins}};
    for (const auto& [name, items] : arrays)
        if (!items->empty()) out += ",\"" + std::string(name) + "\":" + array(*items);
    if (!extraMembers.empty()) out += "," + extraMembers;
    return out + "}";
}

std::vector<uint8_t> encodeGlb(const std::string& json, const std::vector<uint8_t>& bin) {
    std::string paddedJson = json;
    while (paddedJson.size() % 4 != 0) paddedJson += ' ';
    std::vector<uint8_t> paddedBin = bin;
    while (paddedBin.size() % 4 != 0) paddedBin.push_back(0);
    const size_t total = 12 + 8 + paddedJson.size() + (bin.empty() ? 0 : 8 + paddedBin.size());
    std::vector<uint8_t> glb = {'g', 'l', 'T', 'F'};
    putLittleEndian32(glb, 2);
    putLittleEndian32(glb, static_cast<uint32_t>(total));
    putLittleEndian32(glb, static_cast<uint32_t>(paddedJson.size()));
    putLittleEndian32(glb, 0x4e4f534a);  // "JSON"
    glb.insert(glb.end(), paddedJson.begin(), paddedJson.end());
    if (!bin.empty()) {
        putLittleEndian32(glb, static_cast<uint32_t>(paddedBin.size()));
        putLittleEndian32(glb, 0x004e4942);  // "BIN\0"
        glb.insert(glb.end(), paddedBin.begin(), paddedBin.end());
    }
    return glb;
}

}  // namespace gltf
