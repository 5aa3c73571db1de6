// Hostile files are refused within 1 s and 100 MiB of memory beyond what the
// process held: each is loaded in a child process of its own (fork), whose
// peak resident memory (wait4's ru_maxrss) and wall time are measured.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "loader_test_support.h"

using namespace loader_test;

namespace {

constexpr double kMaxSeconds = 1.0;
constexpr double kMaxExtraMiB = 100.0;

// Resident memory now, in MiB (/proc/self/statm's second field, in pages).
double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Outcome {
    bool refused = false;  // an engine::Error, one line naming the file
    double seconds = 0.0;
    double extraMiB = 0.0;
};

std::ostream& operator<<(std::ostream& out, const Outcome& o) {
    return out << (o.refused ? "refused" : "not refused") << " in " << o.seconds << " s with " << o.extraMiB
               << " MiB more";
}

Outcome loadInChild(const std::filesystem::path& path) {
    std::fflush(nullptr);
    const double before = residentMiB();
    const auto start = std::chrono::steady_clock::now();
    const pid_t child = fork();
    if (child == 0) {
        int code = 2;
        try {
            engine::loadScene(path);
            code = 1;
        } catch (const engine::Error& e) {
            const std::string message = e.what();
            code = message.find('\n') == std::string::npos && message.rfind(path.string() + ": ", 0) == 0 ? 0 : 3;
        } catch (...) {
        }
        _exit(code);
    }
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    Outcome o;
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.refused = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    o.extraMiB = double(usage.ru_maxrss) / 1024.0 - before;  // ru_maxrss is in KiB
    return o;
}

void expectRefusedWithinBounds(const std::filesystem::path& path) {
    const Outcome o = loadInChild(path);
    EXPECT_TRUE(o.refused) << o;
    EXPECT_LT(o.seconds, kMaxSeconds) << o;
    EXPECT_LT(o.extraMiB, kMaxExtraMiB) << o;
    std::printf("%s: %.3f s, %.1f MiB more\n", path.filename().c_str(), o.seconds, o.extraMiB);
}

// A triangle whose image 0 is `image` (a bufferView image in the GLB).
std::vector<uint8_t> glbWithImage(const std::vector<uint8_t>& image, const std::string& mime) {
    GltfBuilder g;
    const int positions = g.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int uvs = g.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1}, "VEC2", kFloat);
    const int view = g.addView(g.bin.appendBytes(image.data(), image.size(), 4), image.size());
    g.images = {R"({"bufferView":)" + std::to_string(view) + R"(,"mimeType":")" + mime + R"("})"};
    g.textures = {R"({"source":0})"};
    g.materials = {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})"};
    g.addMesh(R"("POSITION":)" + std::to_string(positions) + R"(,"TEXCOORD_0":)" + std::to_string(uvs),
              R"("material":0)");
    g.nodes = {R"({"mesh":0})"};
    g.scenes = {R"({"nodes":[0]})"};
    return encodeGlb(g.glbJson(), g.bin.bytes());
}

// A baseline JPEG claiming width x height and holding no scan: SOI; SOF0
// (length 17, 8 bits, height, width, three components); EOI.
std::vector<uint8_t> jpegClaimingSize(uint16_t width, uint16_t height) {
    const uint8_t h = uint8_t(height >> 8), l = uint8_t(height), wh = uint8_t(width >> 8), wl = uint8_t(width);
    return {0xff, 0xd8, 0xff, 0xc0, 0x00, 0x11, 0x08, h,    l,    wh,   wl,  0x03,
            0x01, 0x22, 0x00, 0x02, 0x11, 0x01, 0x03, 0x11, 0x01, 0xff, 0xd9};
}

std::string triangleWith(const std::string& members) {
    GltfBuilder g;
    const int positions = g.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    g.addMesh(R"("POSITION":)" + std::to_string(positions));
    g.nodes = {R"({"mesh":0})"};
    g.scenes = {R"({"nodes":[0]})"};
    g.extraMembers = members;
    return g.json();
}

}  // namespace

TEST(HostileBounds, AnAccessorClaimingBillionsOfElements) {
    TempDir dir;
    GltfBuilder g;
    g.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    g.accessors[0] = R"({"bufferView":0,"componentType":5126,"count":4000000000,"type":"VEC3"})";
    g.addMesh(R"("POSITION":0)");
    g.nodes = {R"({"mesh":0})"};
    g.scenes = {R"({"nodes":[0]})"};
    expectRefusedWithinBounds(dir.write("billions.gltf", g.json()));
    // The same without a bufferView: zeros, which nothing needs to read.
    g.accessors[0] = R"({"componentType":5126,"count":4000000000,"type":"VEC3"})";
    expectRefusedWithinBounds(dir.write("billions_of_zeros.gltf", g.json()));
}

TEST(HostileBounds, ImagesWhoseHeadersClaimHugeSizes) {
    TempDir dir;
    // Within the 16384 a side that a texture may have, but not what the file holds.
    expectRefusedWithinBounds(dir.write("png.glb", glbWithImage(pngClaimingSize(16000, 16000), "image/png")));
    expectRefusedWithinBounds(dir.write("jpeg.glb", glbWithImage(jpegClaimingSize(16000, 16000), "image/jpeg")));
    expectRefusedWithinBounds(
        dir.write("png_huge.glb", glbWithImage(pngClaimingSize(1u << 30, 1u << 30), "image/png")));
}

TEST(HostileBounds, DeepAndWideNodeGraphs) {
    TempDir dir;
    constexpr int kNodes = 200000;
    std::string deep = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[)";
    for (int i = 0; i < kNodes; ++i)
        deep += (i ? "," : "") + (i + 1 < kNodes ? R"({"children":[)" + std::to_string(i + 1) + "]}" : "{}");
    expectRefusedWithinBounds(dir.write("deep.gltf", deep + "]}"));
    // A node listed as its own descendant's child: a cycle.
    expectRefusedWithinBounds(dir.write(
        "cycle.gltf",
        R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"children":[1]},{"children":[0]}]})"));
    std::string wide = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"children":[)";
    for (int i = 1; i <= kNodes; ++i) wide += (i > 1 ? "," : "") + std::to_string(i);
    wide += "]}";
    for (int i = 1; i <= kNodes; ++i) wide += R"(,{"mesh":0})";
    wide +=
        R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"accessors":[{"componentType":5126,"count":3,"type":"VEC3","max":[1,1,1],"min":[0,0,0]}]})";
    expectRefusedWithinBounds(dir.write("wide.gltf", wide));
}

TEST(HostileBounds, HugeSparseCounts) {
    TempDir dir;
    GltfBuilder g;
    g.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int indices = g.addView(g.bin.append(std::vector<uint32_t>{0, 1}), 8);
    const int values = g.addView(g.bin.append(std::vector<float>(6, 0.5f)), 24);
    g.accessors[0] = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":3000000000,)"
                     R"("indices":{"bufferView":)" +
                     std::to_string(indices) + R"(,"componentType":5125},"values":{"bufferView":)" +
                     std::to_string(values) + "}}}";
    g.addMesh(R"("POSITION":0)");
    g.nodes = {R"({"mesh":0})"};
    g.scenes = {R"({"nodes":[0]})"};
    expectRefusedWithinBounds(dir.write("sparse.gltf", g.json()));
}

TEST(HostileBounds, JsonNestedOrRepeatedWithoutEnd) {
    TempDir dir;
    expectRefusedWithinBounds(
        dir.write("nested.gltf", R"({"asset":{"version":"2.0"},"extras":)" + std::string(10000000, '[')));
    // 8 million numbers in one array: 16 MB of text.
    std::string repeated = R"({"asset":{"version":"2.0"},"extras":[0)";
    repeated.reserve(16100000);
    for (int i = 0; i < 8000000; ++i) repeated += ",0";
    expectRefusedWithinBounds(dir.write("repeated.gltf", repeated + "]"));
    // A member repeated: 2 million times the same key.
    std::string keys = R"({"asset":{"version":"2.0"})";
    for (int i = 0; i < 2000000; ++i) keys += R"(,"scene":0)";
    expectRefusedWithinBounds(dir.write("keys.gltf", keys + "}"));
}

TEST(HostileBounds, AGlbWhoseChunkLengthsLie) {
    TempDir dir;
    std::vector<uint8_t> glb = encodeGlb(triangleWith(""), {});
    const auto word = [&](size_t at, uint32_t v) { std::memcpy(glb.data() + at, &v, 4); };
    std::vector<uint8_t> lyingJson = glb;
    std::memcpy(lyingJson.data() + 12, "\xf0\xff\xff\xff", 4);
    expectRefusedWithinBounds(dir.write("json_chunk.glb", lyingJson));
    word(8, 0xfffffff0u);  // the total length
    expectRefusedWithinBounds(dir.write("total.glb", glb));
}
