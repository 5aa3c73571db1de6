#include "load/textures.h"

#include <optional>
#include <string_view>

#include "image/image_module.h"
#include "load/accessor_reader.h"
#include "load/gltf_values.h"

namespace engine::gltf {

namespace {

Filter magFilter(int value, const Diagnostics& diag, const std::string& what) {
    switch (value) {
        case -1:  // undefined: the renderer's choice
        case TINYGLTF_TEXTURE_FILTER_LINEAR: return Filter::Linear;
        case TINYGLTF_TEXTURE_FILTER_NEAREST: return Filter::Nearest;
        default: diag.fail(what + " has an invalid magFilter " + std::to_string(value));
    }
}

struct MinFilter {
    Filter filter;
    MipmapMode mipmapMode;
};

MinFilter minFilter(int value, const Diagnostics& diag, const std::string& what) {
    switch (value) {
        case -1: return {Filter::Linear, MipmapMode::Linear};  // undefined: the renderer's choice
        case TINYGLTF_TEXTURE_FILTER_NEAREST: return {Filter::Nearest, MipmapMode::None};
        case TINYGLTF_TEXTURE_FILTER_LINEAR: return {Filter::Linear, MipmapMode::None};
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: return {Filter::Nearest, MipmapMode::Nearest};
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: return {Filter::Linear, MipmapMode::Nearest};
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return {Filter::Nearest, MipmapMode::Linear};
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: return {Filter::Linear, MipmapMode::Linear};
        default: diag.fail(what + " has an invalid minFilter " + std::to_string(value));
    }
}

Wrap wrapMode(int value, const Diagnostics& diag, const std::string& what) {
    switch (value) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT: return Wrap::Repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
        default: diag.fail(what + " has an invalid wrap mode " + std::to_string(value));
    }
}

Sampler convertSampler(const tinygltf::Sampler& in, const Diagnostics& diag, const std::string& what) {
    Sampler out;
    out.magFilter = magFilter(in.magFilter, diag, what);
    const MinFilter min = minFilter(in.minFilter, diag, what);
    out.minFilter = min.filter;
    out.mipmapMode = min.mipmapMode;
    out.wrapS = wrapMode(in.wrapS, diag, what);
    out.wrapT = wrapMode(in.wrapT, diag, what);
    return out;
}

std::string imageLabel(const tinygltf::Image& image, size_t index) {
    std::string label = "image " + std::to_string(index);
    if (!image.uri.empty())
        label += " (" + quoted(image.uri) + ")";
    else if (!image.name.empty())
        label += " (" + quoted(image.name) + ")";
    return label;
}

// The bytes of a base64 data URI ("data:MIME;base64,..."), with its mime type.
std::optional<std::vector<uint8_t>> dataUriBytes(const std::string& uri, std::string& mimeType) {
    static constexpr std::string_view kBase64 = ";base64,";
    if (uri.rfind("data:", 0) != 0) return std::nullopt;
    const size_t marker = uri.find(kBase64);
    if (marker == std::string::npos) return std::nullopt;
    if (mimeType.empty()) mimeType = uri.substr(5, marker - 5);
    // Base64 (RFC 4648), stopping at padding; anything else fails the image's decoder.
    std::vector<uint8_t> bytes;
    bytes.reserve((uri.size() - marker) / 4 * 3);
    uint32_t bits = 0;
    int count = 0;
    for (size_t i = marker + kBase64.size(); i < uri.size() && uri[i] != '='; ++i) {
        const char c = uri[i];
        const int value = c >= 'A' && c <= 'Z'   ? c - 'A'
                          : c >= 'a' && c <= 'z' ? c - 'a' + 26
                          : c >= '0' && c <= '9' ? c - '0' + 52
                          : c == '+'             ? 62
                          : c == '/'             ? 63
                                                 : -1;
        if (value < 0) return std::nullopt;
        bits = (bits << 6) | uint32_t(value);
        if ((count += 6) >= 8) {
            count -= 8;
            bytes.push_back(uint8_t(bits >> count));
        }
    }
    return bytes;
}

ImageJob makeJob(const tinygltf::Model& model, size_t index, const Diagnostics& diag) {
    const tinygltf::Image& image = model.images[index];
    ImageJob job;
    job.label = imageLabel(image, index);
    job.name = !image.name.empty() ? image.name : !image.uri.empty() ? image.uri : "image " + std::to_string(index);
    job.encoded.mimeType = image.mimeType;
    job.encoded.uri = image.uri;
    if (image.bufferView >= 0) {
        const ByteRange bytes = bufferViewBytes(model, image.bufferView, diag, job.label);
        job.encoded.data = bytes.data;
        job.encoded.size = bytes.size;
    } else if (!image.image.empty()) {
        job.encoded.data = image.image.data();
        job.encoded.size = image.image.size();
    } else if (std::optional<std::vector<uint8_t>> bytes = dataUriBytes(image.uri, job.encoded.mimeType)) {
        // tinygltf decodes data URIs of PNG and JPEG only (not image/webp).
        job.decodedUri = std::move(*bytes);
        job.encoded.data = job.decodedUri.data();
        job.encoded.size = job.decodedUri.size();
    } else {
        // tinygltf only warns when an external image cannot be read.
        diag.fail(job.label + " cannot be read: the file is missing, empty or unreadable");
    }
    return job;
}

}  // namespace

std::vector<ImageJob> buildTextures(const tinygltf::Model& model, Diagnostics& diag, Scene& scene) {
    scene.samplers.reserve(model.samplers.size());
    for (size_t i = 0; i < model.samplers.size(); ++i) {
        const tinygltf::Sampler& sampler = model.samplers[i];
        scene.samplers.push_back(convertSampler(sampler, diag, describe("sampler", i, sampler.name)));
    }

    std::vector<ImageJob> jobs;
    std::vector<int> jobOfImage(model.images.size(), -1);
    scene.textures.reserve(model.textures.size());
    for (size_t i = 0; i < model.textures.size(); ++i) {
        const tinygltf::Texture& in = model.textures[i];
        const std::string what = describe("texture", i, in.name);
        Texture out;
        out.sampler = checkIndex(in.sampler, model.samplers.size(), diag, what, "sampler");
        // EXT_texture_webp's image is preferred; `source` is then the
        // fallback for viewers without WebP.
        int source = in.source;
        if (const tinygltf::Value* webp = findExtension(in.extensions, "EXT_texture_webp", diag, what))
            if (const std::optional<int> image = intMember(*webp, "source", diag, what + " EXT_texture_webp")) {
                const char* why = nullptr;
                if (in.source < 0 || findImageModule(&why))
                    source = *image;
                else
                    diag.warn(what + " EXT_texture_webp: WebP cannot be decoded (" + std::string(why) +
                              "); its fallback source is drawn");
            }
        if (source == -1) {
            // glTF allows it: KHR_texture_basisu and the like put their image
            // in an extension (one the file requires has been refused
            // already), or there is none.
            diag.warn(what + " has no PNG, JPEG or WebP source" +
                      (in.extensions.empty() ? std::string()
                                             : " (only one from unsupported extension " +
                                                   quoted(in.extensions.begin()->first) + ")") +
                      "; materials are drawn without it");
            scene.textures.push_back(out);
            continue;
        }
        const size_t image = requireIndex(source, model.images.size(), diag, what, "image");
        if (jobOfImage[image] < 0) {
            jobOfImage[image] = static_cast<int>(jobs.size());
            jobs.push_back(makeJob(model, image, diag));
        }
        out.image = jobOfImage[image];
        scene.textures.push_back(out);
    }
    return jobs;
}

}  // namespace engine::gltf
