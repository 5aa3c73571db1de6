#include "reflect/image/image_io.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "reflect/base/fault_injection.h"
#include "image/image_module.h"
#include "image/jpeg_codec.h"
#include "image/png_codec.h"
#include "reflect/base/error.h"

namespace engine {

// By table: a panorama has millions of bytes.
float srgbByteToLinear(uint8_t value) {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t;
        for (int i = 0; i < 256; ++i) {
            const float c = i / 255.0f;
            t[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        return t;
    }();
    return table[value];
}

namespace {

namespace fs = std::filesystem;

// PNG and JPEG, glTF's formats, have codecs of their own; the rest go
// through the image module.
enum class Codec { Png, Jpeg, Module };

Codec codecForBytes(std::span<const uint8_t> bytes) {
    static constexpr uint8_t kPng[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    static constexpr uint8_t kJpeg[] = {0xff, 0xd8, 0xff};
    if (bytes.size() >= sizeof(kPng) && std::memcmp(bytes.data(), kPng, sizeof(kPng)) == 0) return Codec::Png;
    if (bytes.size() >= sizeof(kJpeg) && std::memcmp(bytes.data(), kJpeg, sizeof(kJpeg)) == 0) return Codec::Jpeg;
    return Codec::Module;
}

Codec codecForExtension(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    if (extension == ".png") return Codec::Png;
    if (extension == ".jpg" || extension == ".jpeg") return Codec::Jpeg;
    return Codec::Module;
}

const ReflectImageModule& requireImageModule(const fs::path& path) {
    const char* why = nullptr;
    const ReflectImageModule* module = findImageModule(&why);
    if (!module) throw Error(path.string() + ": " + why);
    return *module;
}

// A file's first `limit` bytes (all of them, by default). Read, not mapped:
// a file cut short while it is decoded would be a SIGBUS, not an error.
std::vector<uint8_t> readFileBytes(const fs::path& path, size_t limit = SIZE_MAX) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(path.string() + ": cannot read image: " + std::strerror(errno));
    struct stat status {};
    if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) {
        ::close(fd);
        throw Error(path.string() + ": cannot read image: not a regular file");
    }
    std::vector<uint8_t> bytes;
    try {
        bytes.resize(std::min(size_t(status.st_size), limit));
    } catch (const std::bad_alloc&) {
        ::close(fd);
        throw Error(path.string() + ": cannot read image: out of memory for " + std::to_string(status.st_size) + " bytes");
    }
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) {
            const std::string why = got < 0 ? std::strerror(errno) : "the file got shorter while it was read";
            ::close(fd);
            throw Error(path.string() + ": cannot read image: " + why);
        }
        done += size_t(got);
    }
    ::close(fd);
    if (bytes.empty()) throw Error(path.string() + ": cannot read image: the file is empty");
    return bytes;
}

// Decodes a PNG or JPEG file into `destination`.
void decodeBuiltIn(Codec codec, std::span<const uint8_t> bytes, const fs::path& path, uint32_t maxDimension,
                   const RgbaDestination& destination) {
    try {
        if (codec == Codec::Png)
            decodePng(bytes, maxDimension, destination);
        else
            decodeJpeg(bytes, maxDimension, destination);
    } catch (const ImageCodecError& e) {
        throw Error(path.string() + ": cannot read image: " + e.what());
    }
}

// What the module's allocate callback fills in; a refusal's reason stays
// here, since no exception may cross the module's C interface.
struct ModuleRead {
    uint32_t maxDimension = 0;
    Pixels* pixels = nullptr;              // 8-bit results
    RadianceImage* radiance = nullptr;     // float results, where accepted
    std::string refusal;
};

void* allocateForModule(void* context, uint32_t width, uint32_t height, int isFloat) {
    auto& read = *static_cast<ModuleRead*>(context);
    try {
        checkImageSize(width, height, read.maxDimension);
        if (isFloat) {
            read.radiance->width = width;
            read.radiance->height = height;
            read.radiance->rgba.resize(size_t(width) * height);
            return read.radiance->rgba.data();
        }
        read.pixels->width = width;
        read.pixels->height = height;
        read.pixels->rgba.resize(size_t(width) * height * 4);
        return read.pixels->rgba.data();
    } catch (const std::exception& e) {
        read.refusal = e.what();
        return nullptr;
    }
}

void readThroughModule(const fs::path& path, ModuleRead& read) {
    const ReflectImageModule& module = requireImageModule(path);
    char error[512] = "";
    if (module.read(path.c_str(), read.radiance != nullptr, &read, allocateForModule, error, sizeof error) != 0)
        throw Error(path.string() + ": cannot read image: " + (read.refusal.empty() ? error : read.refusal));
}

// Half floats on the GPU: NaN, infinite and negative light from a hostile
// file become finite, and a texel brighter than kMaxRadiance is scaled down
// as a whole, keeping its hue.
glm::vec4 finiteRadiance(glm::vec4 texel) {
    for (int c = 0; c < 4; ++c)
        texel[c] = std::isnan(texel[c]) ? 0.0f : std::clamp(texel[c], 0.0f, std::numeric_limits<float>::max());
    const float peak = std::max(texel.r, std::max(texel.g, texel.b));
    if (peak > kMaxRadiance) {
        const glm::vec3 scaled = glm::vec3(texel) * (kMaxRadiance / peak);
        texel = glm::vec4(scaled, std::min(texel.a, 1.0f));
    }
    return texel;
}

// A machine's failure (a full disk, a quota, an I/O error) is transient: a
// retry elsewhere or later may succeed.
[[noreturn]] void throwWriteError(const fs::path& path, int error, const std::string& doing = "") {
    const std::string message = path.string() + ": cannot write: " + doing + std::strerror(error);
    if (error == ENOSPC || error == EDQUOT || error == EIO) throw TransientError(message);
    throw Error(message);
}

// The file for `temporary`, open for writing. Where the file system can, it
// is made without a name (O_TMPFILE) and named `temporary` only once
// complete (nameTemporary), so that a write cut short by a signal or a crash
// leaves nothing behind; elsewhere it is created under that name.
struct TemporaryFile {
    std::FILE* file = nullptr;
    bool unnamed = false;
};

TemporaryFile createTemporary(const fs::path& temporary, const fs::path& path) {
    const fs::path directory = temporary.parent_path().empty() ? fs::path(".") : temporary.parent_path();
    TemporaryFile out;
    // Naming it later goes through /proc/self/fd.
    int fd =
        access("/proc/self/fd", X_OK) == 0 ? ::open(directory.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666) : -1;
    out.unnamed = fd >= 0;
    if (fd < 0) fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throwWriteError(path, errno, "cannot create a file in " + directory.string() + ": ");
    out.file = fdopen(fd, "wb");
    if (!out.file) {
        const int error = errno;
        ::close(fd);
        throwWriteError(path, error);
    }
    return out;
}

void nameTemporary(const TemporaryFile& temporaryFile, const fs::path& temporary, const fs::path& path) {
    if (!temporaryFile.unnamed) return;
    const std::string self = "/proc/self/fd/" + std::to_string(fileno(temporaryFile.file));
    if (linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temporary.c_str(), AT_SYMLINK_FOLLOW) != 0)
        throwWriteError(path, errno);
}

// Writes the encoded image into `temporary`, flushed to disk.
void encodeInto(const fs::path& temporary, const fs::path& path, const Pixels& pixels, bool keepAlpha) {
    const Codec codec = codecForExtension(path);
    if (codec == Codec::Module) {
        char error[512] = "";
        if (requireImageModule(path).write(temporary.c_str(), pixels.width, pixels.height, keepAlpha ? 4 : 3,
                                           pixels.rgba.data(), error, sizeof error) != 0)
            throw Error(path.string() + ": cannot write: " + error);
        if (int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
        return;
    }
    const TemporaryFile temporaryFile = createTemporary(temporary, path);
    const auto close = [](std::FILE* f) { std::fclose(f); };
    std::unique_ptr<std::FILE, decltype(close)> file(temporaryFile.file, close);
    try {
        if (codec == Codec::Png)
            encodePng(file.get(), pixels, keepAlpha);
        else
            encodeJpeg(file.get(), pixels);
    } catch (const ImageCodecError& e) {
        // The codecs' writers stop at the first short fwrite, errno still its.
        const int error = errno;
        if (std::ferror(file.get())) throwWriteError(path, error);
        throw Error(path.string() + ": cannot write: " + e.what());
    }
    // As a full disk fails: part of the file written, then ENOSPC.
    if (faultInjected(Fault::WriteFull)) throwWriteError(path, ENOSPC);
    const bool flushed = std::fflush(file.get()) == 0 && ::fsync(fileno(file.get())) == 0;
    const int flushError = errno;
    if (!flushed) throwWriteError(path, flushError);
    nameTemporary(temporaryFile, temporary, path);
    if (std::fclose(file.release()) != 0) throwWriteError(path, errno);
}

}  // namespace

std::string imageFormatProblem(const fs::path& path) {
    const std::string unknown = "unknown image format (use .png, .jpg, .tif, .exr, ...)";
    if (path.extension().empty()) return unknown;
    if (codecForExtension(path) != Codec::Module) return "";
    const char* why = nullptr;
    const ReflectImageModule* module = findImageModule(&why);
    if (!module) return why;
    return module->canWrite(path.c_str()) ? "" : unknown;
}

namespace {

// writeImage's temporary file while it exists, for imageBeingWritten: the
// name is copied into the buffer, then published through the atomic pointer
// (lock-free, so a signal handler on any thread may read it).
char temporaryName[4096] = "";
std::atomic<const char*> temporaryInProgress{""};
static_assert(std::atomic<const char*>::is_always_lock_free);

// Publishes `temporary` while it lives (writeImage calls are one at a time).
class TemporaryInProgress {
public:
    explicit TemporaryInProgress(const fs::path& temporary) {
        const std::string& name = temporary.native();
        if (name.size() < sizeof temporaryName) {
            std::memcpy(temporaryName, name.c_str(), name.size() + 1);
            temporaryInProgress.store(temporaryName, std::memory_order_release);
        }
    }
    ~TemporaryInProgress() { temporaryInProgress.store("", std::memory_order_release); }
};

}  // namespace

const char* imageBeingWritten() { return temporaryInProgress.load(std::memory_order_acquire); }

std::string fileTargetProblem(const fs::path& path) {
    const fs::path directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (!fs::is_directory(directory)) return "directory " + directory.string() + " does not exist";
    // A rename would replace a FIFO, a device or a socket with a file, and
    // fail on a folder.
    std::error_code statError;
    const fs::file_status existing = fs::status(path, statError);
    if (fs::exists(existing) && !fs::is_regular_file(existing)) return "it exists and is not a regular file";
    return {};
}

std::string imageTargetProblem(const fs::path& path) {
    if (std::string problem = fileTargetProblem(path); !problem.empty()) return problem;
    return imageFormatProblem(path);
}

void writeImage(const fs::path& path, const Pixels& pixels, bool keepAlpha) {
    if (const std::string problem = imageTargetProblem(path); !problem.empty())
        throw Error(path.string() + ": cannot write: " + problem);

    // A name unique to this process and call, in the target's own directory so
    // that the rename is atomic.
    static std::atomic<int> counter{0};
    fs::path temporary = path;
    temporary.replace_filename("." + path.filename().string() + ".tmp" + std::to_string(getpid()) + "-" +
                               std::to_string(counter++) + path.extension().string());
    std::error_code ignored;
    const TemporaryInProgress inProgress(temporary);
    try {
        encodeInto(temporary, path, pixels, keepAlpha);
    } catch (...) {
        fs::remove(temporary, ignored);
        throw;
    }
    // On disk before it takes the target's name, so that a crash leaves the
    // old file or the new one, never a torn one.
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, ignored);
        throw Error(path.string() + ": cannot write: " + error.message());
    }
}

namespace {

// Decodes `path` into 8-bit `pixels`, or, through the module and where
// `radiance` is given, a float file into `radiance`. A module's file is
// opened by the module, not read here first.
void readInto(const fs::path& path, uint32_t maxDimension, Pixels& pixels, RadianceImage* radiance) {
    if (codecForBytes(readFileBytes(path, 8)) == Codec::Module) {
        ModuleRead read{maxDimension, &pixels, radiance};
        readThroughModule(path, read);
        return;
    }
    const std::vector<uint8_t> file = readFileBytes(path);
    decodeBuiltIn(codecForBytes(file), file, path, maxDimension, [&](uint32_t width, uint32_t height) {
        pixels.width = width;
        pixels.height = height;
        pixels.rgba.resize(size_t(width) * height * 4);
        return pixels.rgba.data();
    });
}

}  // namespace

Pixels readImage(const fs::path& path, uint32_t maxDimension) {
    Pixels pixels;
    readInto(path, maxDimension, pixels, nullptr);
    return pixels;
}

RadianceImage readRadianceImage(const fs::path& path, uint32_t maxDimension) {
    // Float files (HDR, EXR) hold linear radiance; integer ones (PNG, JPEG)
    // hold sRGB-encoded colour.
    Pixels bytes;
    RadianceImage image;
    readInto(path, maxDimension, bytes, &image);
    if (!image.rgba.empty()) {
        for (glm::vec4& texel : image.rgba) texel = finiteRadiance(texel);
        return image;
    }
    image.width = bytes.width;
    image.height = bytes.height;
    image.rgba.resize(size_t(bytes.width) * bytes.height);
    for (size_t i = 0; i < image.rgba.size(); ++i) {
        const uint8_t* p = &bytes.rgba[4 * i];
        image.rgba[i] = glm::vec4(srgbByteToLinear(p[0]), srgbByteToLinear(p[1]), srgbByteToLinear(p[2]), p[3] / 255.0f);
    }
    return image;
}

}  // namespace engine
