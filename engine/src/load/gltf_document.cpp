#include "load/gltf_document.h"

#include "load/extensions.h"
#include "load/meshopt_views.h"
#include "load/tinygltf_workarounds.h"

#include <algorithm>
#include <vector>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace engine::gltf {

namespace {

// tinygltf recurses once per JSON nesting level and overflows the stack at a
// few tens of thousands; real glTF files stay below ten.
constexpr int kMaxJsonNesting = 128;
// About 40 MiB parsed; a scene needs some ten values an item.
constexpr uint64_t kMaxJsonValues = uint64_t{1} << 20;
// A material, as tinygltf and then the scene hold it, takes about 5 KiB:
// 16384 of them 80 MiB.
constexpr uint64_t kMaxTopLevelItems = uint64_t{1} << 14;

// tinygltf takes buffer lengths as unsigned int.
constexpr uintmax_t kMaxFileSize = std::numeric_limits<unsigned int>::max();

constexpr size_t kGlbHeaderSize = 20;  // file header (12) + JSON chunk header (8)

bool readWholeFile(const std::string& path, std::vector<unsigned char>& out, std::string& err) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        err = "no such file";
        return false;
    }
    // Directories, FIFOs and devices would fail or block in the read below.
    if (!std::filesystem::is_regular_file(status)) {
        err = "not a regular file";
        return false;
    }
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        err = ec.message();
        return false;
    }
    if (size > kMaxFileSize) {
        err = "larger than 4 GiB";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        err = "cannot open";
        return false;
    }
    out.resize(static_cast<size_t>(size));
    in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size));
    if (static_cast<uintmax_t>(in.gcount()) != size) {
        err = "read error";
        return false;
    }
    return true;
}

// Where tinygltf may look for external files: relative to the glTF file's
// folder, never the working directory (tinygltf tries it too, which would
// make a missing file depend on where the program runs). Confined, only
// inside that folder, compared after resolving "..", "." and links, so that
// a URI like "../../etc/passwd" stays outside.
struct FileAccess {
    std::string prefix;             // the folder as tinygltf joins paths to it, with its '/'
    std::filesystem::path baseDir;  // canonical
    bool confined = false;
    std::vector<std::string> refused;  // files outside the folder asked for
};

bool insideBaseDir(const std::filesystem::path& baseDir, const std::string& path) {
    std::error_code ec;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
    if (ec) return false;
    auto base = baseDir.begin(), candidate = resolved.begin();
    for (; base != baseDir.end(); ++base, ++candidate)
        if (candidate == resolved.end() || *candidate != *base) return false;
    return candidate != resolved.end();
}

bool fileExists(const std::string& path, void* user) {
    auto* access = static_cast<FileAccess*>(user);
    if (path.rfind(access->prefix, 0) != 0) return false;
    if (access->confined && !insideBaseDir(access->baseDir, path)) {
        access->refused.push_back(path.substr(access->prefix.size()));
        return false;
    }
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readFileForTinygltf(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::string reason;
    if (readWholeFile(path, *out, reason)) return true;
    if (err) *err += reason;
    return false;
}

bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    image->as_is = true;
    // For a bufferView image tinygltf passes an unchecked pointer into the
    // buffer: leave it alone, the bytes are read later through a checked view.
    if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

bool hasGlbMagic(const std::vector<unsigned char>& bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

// What parsing the JSON would build, found in one pass over its text
// before anything is built.
struct JsonShape {
    int deepest = 0;               // nesting of arrays and objects
    uint64_t values = 0;           // array elements and object members, about (their separators)
    uint64_t largestTopArray = 0;  // elements of the largest array in the top-level object (nodes, accessors, ...)
};

JsonShape jsonShape(std::string_view json) {
    JsonShape shape;
    std::vector<char> open;  // the containers around the current character
    uint64_t topArray = 0;
    bool inString = false;
    bool escaped = false;
    for (char c : json) {
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            open.push_back(c);
            shape.deepest = std::max(shape.deepest, int(open.size()));
            if (shape.deepest > kMaxJsonNesting) return shape;  // refused whatever the rest holds, as below
            if (open.size() == 2 && c == '[') topArray = 1;
        } else if (c == ']' || c == '}') {
            if (!open.empty()) open.pop_back();
        } else if (c == ',') {
            ++shape.values;
            if (open.size() == 2 && open.back() == '[') shape.largestTopArray = std::max(shape.largestTopArray, ++topArray);
            if (shape.values > kMaxJsonValues || shape.largestTopArray > kMaxTopLevelItems) return shape;
        }
    }
    shape.largestTopArray = std::max(shape.largestTopArray, topArray);
    return shape;
}

std::string_view jsonText(const std::vector<unsigned char>& bytes, bool binary) {
    const char* chars = reinterpret_cast<const char*>(bytes.data());
    if (!binary) return {chars, bytes.size()};
    if (bytes.size() < kGlbHeaderSize) return {};
    uint32_t chunkLength = 0;
    std::memcpy(&chunkLength, bytes.data() + 12, 4);
    const size_t available = bytes.size() - kGlbHeaderSize;
    return {chars + kGlbHeaderSize, std::min<size_t>(chunkLength, available)};
}

// "MAJOR.MINOR", as the specification writes versions; false for anything else.
bool parseVersion(const std::string& text, unsigned& major, unsigned& minor) {
    const size_t dot = text.find('.');
    if (dot == 0 || dot == std::string::npos || dot + 1 == text.size()) return false;
    const auto digits = [](std::string_view part) {
        return part.size() <= 6 && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    const std::string_view all(text);
    if (!digits(all.substr(0, dot)) || !digits(all.substr(dot + 1))) return false;
    major = static_cast<unsigned>(std::stoul(text.substr(0, dot)));
    minor = static_cast<unsigned>(std::stoul(text.substr(dot + 1)));
    return true;
}

// This reader reads glTF 2.x: a later minor version may add what it ignores,
// but a file whose minVersion is above 2.0 says it needs what it lacks.
void checkVersion(const tinygltf::Asset& asset, Diagnostics& diag) {
    unsigned major = 0, minor = 0;
    if (!parseVersion(asset.version, major, minor))
        diag.fail("asset.version " + gltf::quoted(asset.version) + " is not a glTF version (MAJOR.MINOR)");
    if (major == 1)
        diag.fail("is glTF " + asset.version +
                  ", which is not supported: convert it to glTF 2.0 (for example with gltf-pipeline)");
    if (major != 2) diag.fail("is glTF " + asset.version + ", which is not supported (only glTF 2.x is)");
    if (asset.minVersion.empty()) return;
    if (!parseVersion(asset.minVersion, major, minor))
        diag.fail("asset.minVersion " + gltf::quoted(asset.minVersion) + " is not a glTF version (MAJOR.MINOR)");
    if (major > 2 || (major == 2 && minor > 0))
        diag.fail("needs glTF " + asset.minVersion + " (asset.minVersion), and only glTF 2.0 is supported");
}

// tinygltf does not read a GLB header's version: a glTF 1.0 binary
// (KHR_binary_glTF, container version 1) would fail with a bare "invalid".
void checkGlbContainerVersion(const std::vector<unsigned char>& bytes, Diagnostics& diag) {
    if (!hasGlbMagic(bytes) || bytes.size() < 8) return;
    uint32_t version = 0;
    std::memcpy(&version, bytes.data() + 4, 4);
    if (version == 1)
        diag.fail("is a glTF 1.0 binary, which is not supported: convert it to glTF 2.0 (for example with gltf-pipeline)");
    if (version != 2)
        diag.fail("is a GLB of container version " + std::to_string(version) + ", which is not supported (only 2 is)");
}

bool hasGlbExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".glb";
}

// Errors of tinygltf 2.7 about what glTF 2.0 allows, after which it goes on
// reading as the specification says: dropped, or made a warning. A channel
// without target.node (its target is an extension's, such as
// KHR_animation_pointer's) is dropped by tinygltf.
std::string withoutFalseErrors(const std::string& err, Diagnostics& diag) {
    static const std::string_view kFalse[] = {"'inverseBindMatrices' property is missing in Skin.",
                                              "'node' property is missing."};
    static const std::string_view kChannelWithoutNode = "`node` field is missing in animation.channels.target";
    std::string kept;
    size_t start = 0;
    while (start < err.size()) {
        size_t end = err.find('\n', start);
        if (end == std::string::npos) end = err.size();
        const std::string_view line(err.data() + start, end - start);
        if (line == kChannelWithoutNode)
            diag.warn("an animation channel has no target node (an extension's target); skipped");
        else if (std::find(std::begin(kFalse), std::end(kFalse), line) == std::end(kFalse))
            kept.append(line).append("\n");
        start = end + 1;
    }
    return kept;
}

// The names in the document's "extensionsRequired" array, read from its text:
// for when tinygltf fails on what such an extension puts in the file (a Draco
// primitive's accessors without bufferViews) before it says which it is.
std::vector<std::string> requiredExtensions(std::string_view json) {
    std::vector<std::string> names;
    const size_t key = json.find("\"extensionsRequired\"");
    if (key == std::string_view::npos) return names;
    const size_t open = json.find('[', key), close = json.find(']', key);
    if (open == std::string_view::npos || close == std::string_view::npos || close < open) return names;
    for (size_t at = json.find('"', open); at < close; at = json.find('"', at + 1)) {
        const size_t end = json.find('"', at + 1);
        if (end == std::string_view::npos || end > close) break;
        names.emplace_back(json.substr(at + 1, end - at - 1));
        at = end;
    }
    return names;
}

// tinygltf 2.7 refuses a .gltf buffer without a uri, which glTF allows (its
// data may come from an extension, or nothing reads it): such a document is
// read instead as a GLB with a BIN chunk of 4 bytes, its uri-less buffers
// shortened to fit (see tinygltf_workarounds.h); they then hold no data, and a
// bufferView into one is refused when read.
constexpr std::string_view kUriMissing = "'uri' is missing from non binary glTF file buffer.";

std::vector<unsigned char> asGlb(std::string_view json, size_t binBytes) {
    const size_t jsonBytes = (json.size() + 3) / 4 * 4;
    binBytes = (binBytes + 3) / 4 * 4;
    std::vector<unsigned char> glb(12 + 8 + jsonBytes + 8 + binBytes, 0);
    // GLB is little-endian, as is every host this builds for.
    auto word = [&](size_t at, uint32_t v) { std::memcpy(glb.data() + at, &v, 4); };
    std::memcpy(glb.data(), "glTF", 4);
    word(4, 2);
    word(8, static_cast<uint32_t>(glb.size()));
    word(12, static_cast<uint32_t>(jsonBytes));
    word(16, 0x4E4F534A);  // JSON
    std::memcpy(glb.data() + 20, json.data(), json.size());
    std::memset(glb.data() + 20 + json.size(), ' ', jsonBytes - json.size());
    word(20 + jsonBytes, static_cast<uint32_t>(binBytes));
    word(24 + jsonBytes, 0x004E4942);  // BIN
    return glb;
}

// tinygltf decodes data URIs of PNG and JPEG only: for another (image/webp),
// which the loader decodes itself, it warns that no such file exists.
bool aboutDataUriImage(const std::string& line, const tinygltf::Model& model) {
    if (line.rfind("File not found : data:", 0) == 0) return true;
    static constexpr std::string_view kFailed = "Failed to load external 'uri' for image[";
    if (line.rfind(kFailed, 0) != 0) return false;
    const size_t image = std::strtoul(line.c_str() + kFailed.size(), nullptr, 10);
    return image < model.images.size() && model.images[image].uri.rfind("data:", 0) == 0;
}

// glTF: readers must ignore chunks of unknown types. tinygltf 2.7 ignores
// those after the BIN chunk, but refuses one in the BIN chunk's place (a
// GLB without BIN): there, the chunks after the JSON are dropped.
void dropUnknownSecondChunk(std::vector<unsigned char>& glb) {
    uint32_t jsonLength = 0, type = 0;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    const size_t second = kGlbHeaderSize + size_t{jsonLength};
    if (second + 8 > glb.size()) return;
    std::memcpy(&type, glb.data() + second + 4, 4);
    if (type == 0x004E4942) return;  // BIN
    glb.resize(second);
    const auto total = static_cast<uint32_t>(second);
    std::memcpy(glb.data() + 8, &total, 4);
}

// tinygltf 2.7 checks a BIN chunk's length against the GLB's without its
// 8-byte header, and so may read up to 8 bytes past the file's end.
void checkBinChunkFits(const std::vector<unsigned char>& glb, Diagnostics& diag) {
    uint32_t jsonLength = 0, declaredTotal = 0, binLength = 0, type = 0;
    std::memcpy(&declaredTotal, glb.data() + 8, 4);
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    const uint64_t second = kGlbHeaderSize + uint64_t{jsonLength};
    if (second + 8 > glb.size()) return;
    std::memcpy(&binLength, glb.data() + second, 4);
    std::memcpy(&type, glb.data() + second + 4, 4);
    const uint64_t end = second + 8 + binLength;
    const uint64_t available = std::min<uint64_t>(declaredTotal, glb.size());
    if (type == 0x004E4942 && end > available)
        diag.fail("invalid GLB: its BIN chunk ends at byte " + std::to_string(end) + ", past the GLB's end at " +
                  std::to_string(available));
}

// The GLB `glb` with `json` for its JSON chunk, the chunks after it kept.
std::vector<unsigned char> withJsonChunk(const std::vector<unsigned char>& glb, std::string_view json) {
    uint32_t oldLength = 0;
    std::memcpy(&oldLength, glb.data() + 12, 4);
    const size_t rest = std::min<size_t>(kGlbHeaderSize + size_t{oldLength}, glb.size());
    const size_t jsonBytes = (json.size() + 3) / 4 * 4;
    std::vector<unsigned char> out(kGlbHeaderSize + jsonBytes, ' ');
    std::memcpy(out.data(), glb.data(), kGlbHeaderSize);
    std::memcpy(out.data() + kGlbHeaderSize, json.data(), json.size());
    out.insert(out.end(), glb.begin() + static_cast<std::ptrdiff_t>(rest), glb.end());
    const auto total = static_cast<uint32_t>(std::min<size_t>(out.size(), UINT32_MAX));
    const auto length = static_cast<uint32_t>(jsonBytes);
    std::memcpy(out.data() + 8, &total, 4);
    std::memcpy(out.data() + 12, &length, 4);
    return out;
}

}  // namespace

tinygltf::Model parseDocument(const std::filesystem::path& path, bool confineFiles, Diagnostics& diag) {
    std::vector<unsigned char> bytes;
    std::string readError;
    if (!readWholeFile(path.string(), bytes, readError)) diag.fail("cannot read file: " + readError);

    const bool binary = hasGlbMagic(bytes) || hasGlbExtension(path);
    checkGlbContainerVersion(bytes, diag);
    // tinygltf's objects take far more memory than their text: what would
    // not fit is refused before it is parsed.
    const JsonShape shape = jsonShape(jsonText(bytes, binary));
    if (shape.deepest > kMaxJsonNesting)
        diag.fail("JSON nesting is deeper than " + std::to_string(kMaxJsonNesting) + " levels");
    if (shape.values > kMaxJsonValues)
        diag.fail("its JSON has more than " + std::to_string(kMaxJsonValues) + " values");
    if (shape.largestTopArray > kMaxTopLevelItems)
        diag.fail("a top-level array (nodes, accessors, ...) has more than " + std::to_string(kMaxTopLevelItems) +
                  " items");

    const std::string baseDir = path.has_parent_path() ? path.parent_path().string() : std::string(".");
    std::error_code canonicalError;
    // tinygltf's JoinPath.
    FileAccess access{baseDir.back() == '/' ? baseDir : baseDir + '/',
                      std::filesystem::canonical(baseDir, canonicalError), confineFiles};
    if (canonicalError) diag.fail("cannot resolve its folder: " + canonicalError.message());

    if (binary && hasGlbMagic(bytes) && bytes.size() >= kGlbHeaderSize) {
        dropUnknownSecondChunk(bytes);
        checkBinChunkFits(bytes, diag);
    }
    // What tinygltf would refuse, edited in the text (tinygltf_workarounds.h).
    const auto useJson = [&](const std::string& json) {
        bytes = binary ? withJsonChunk(bytes, json) : std::vector<unsigned char>(json.begin(), json.end());
    };
    std::vector<int> patchedAccessors;
    if (jsonText(bytes, binary).find("\"KHR_draco_mesh_compression\"") != std::string_view::npos)
        if (std::optional<PatchedAccessors> patched = withViewForEveryAccessor(jsonText(bytes, binary))) {
            useJson(patched->json);
            patchedAccessors = std::move(patched->accessors);
        }
    if (binary)
        if (std::optional<std::string> shortened = withUrilessBuffersShortened(jsonText(bytes, binary), 1))
            useJson(*shortened);
    // Before the '+' signs are escaped: the file names are as the file gives them.
    const auto fileSize = [&](const std::string& uri) -> std::optional<uint64_t> {
        const std::string file = access.prefix + uri;
        std::error_code ec;
        const uintmax_t size = std::filesystem::file_size(file, ec);
        if (ec || !fileExists(file, &access)) return std::nullopt;
        return size;
    };
    std::optional<LengthenedBuffers> lengthened = withBuffersAsLongAsTheirData(jsonText(bytes, binary), fileSize);
    if (lengthened) {
        useJson(lengthened->json);
        std::string().swap(lengthened->json);
    }
    std::optional<EscapedUris> escaped = withPlusSignsEscaped(jsonText(bytes, binary));
    if (escaped) {
        useJson(escaped->json);
        std::string().swap(escaped->json);
    }

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedImage, nullptr);
    loader.SetFsCallbacks({fileExists, expandFilePath, readFileForTinygltf, nullptr, &access});

    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool ok = false;
    try {
        const auto size = static_cast<unsigned int>(bytes.size());
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, baseDir)
                    : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()), size,
                                                 baseDir);
        if (!binary && !ok && err.find(kUriMissing) != std::string::npos) {
            const std::optional<std::string> shortened = withUrilessBuffersShortened(jsonText(bytes, binary), 0);
            if (shortened && shortened->size() < size_t{1} << 31) {
                const std::vector<unsigned char> glb = asGlb(*shortened, 4);
                model = tinygltf::Model();
                err.clear();
                warn.clear();
                ok = loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), static_cast<unsigned int>(glb.size()),
                                                 baseDir);
                for (size_t b = 0; b < model.buffers.size(); ++b)
                    if (model.buffers[b].uri.empty()) {
                        std::vector<unsigned char>().swap(model.buffers[b].data);
                        if (!isMeshoptFallback(model.buffers[b]))
                            warn += "buffer " + std::to_string(b) + " has no uri: it holds no data\n";
                    }
            }
        }
    } catch (const std::exception& e) {
        diag.fail(std::string("glTF parser failed: ") + e.what());
    }

    if (!access.refused.empty())
        diag.fail(gltf::quoted(access.refused.front()) +
                  " is outside the glTF file's folder, and files are confined to it");
    err = withoutFalseErrors(err, diag);
    if (!ok)
        for (const std::string& extension : requiredExtensions(jsonText(bytes, binary)))
            if (!isSupportedExtension(extension)) diag.fail("requires unsupported extension " + gltf::quoted(extension));
    size_t start = 0;
    while (start < warn.size()) {
        size_t end = warn.find('\n', start);
        if (end == std::string::npos) end = warn.size();
        const std::string line = warn.substr(start, end - start);
        if (!line.empty() && !aboutDataUriImage(line, model)) diag.warn(line);
        start = end + 1;
    }
    // A file of another version fails tinygltf's 2.0 checks for reasons that
    // would only confuse: its version is the error, when it was read.
    if (ok || model.asset.version != tinygltf::Asset().version) checkVersion(model.asset, diag);
    if (!ok || !err.empty()) {
        // tinygltf sometimes fails with only a warning to say why.
        const std::string reason = !err.empty() ? err : warn;
        diag.fail(std::string(binary ? "invalid GLB: " : "invalid glTF: ") +
                  (reason.empty() ? "unknown error" : reason));
    }
    restoreMissingViews(model, patchedAccessors);
    if (escaped) restorePlusSigns(model, *escaped);
    if (lengthened) restoreBufferLengths(model, *lengthened);
    // In a GLB only buffer 0 may stand for the BIN chunk; tinygltf gives
    // every buffer without a uri (a byte of) it.
    if (binary)
        for (size_t b = 1; b < model.buffers.size(); ++b)
            if (model.buffers[b].uri.empty()) {
                std::vector<unsigned char>().swap(model.buffers[b].data);
                if (!isMeshoptFallback(model.buffers[b]))
                    diag.warn("buffer " + std::to_string(b) +
                              " has no uri (only buffer 0 of a GLB is its BIN chunk): it holds no data");
            }
    return model;
}

}  // namespace engine::gltf
