// Writes the loader fuzzer's seed corpus into a folder: small documents that
// between them reach every part of the loader, each as a .gltf (buffers as
// data URIs) and as a .glb. They are the test suite's own (the skinned bar,
// the morphed quad, the analytic grid plain, meshopt- and Draco-compressed),
// a material and node showcase with embedded PNG and JPEG images, and the
// walker scene as a GLB.
//
//   make_fuzz_seeds DIR

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "compressed_documents.h"
#include "deformed_documents.h"
#include "gltf_writer.h"
#include "jpeg_fixture.h"

namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const void* data, size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), std::streamsize(size));
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

void writeBoth(const fs::path& dir, const std::string& name, const gltf::GltfBuilder& document) {
    const std::string json = document.json();
    writeBytes(dir / (name + ".gltf"), json.data(), json.size());
    const std::vector<uint8_t> glb = gltf::encodeGlb(document.glbJson(), document.bin.bytes());
    writeBytes(dir / (name + ".glb"), glb.data(), glb.size());
}

// A textured triangle with most of what a material, a node graph and a
// document can say: every texture slot, texture transforms, the material
// extensions, variants, a sparse accessor, cameras, lights, two scenes.
gltf::GltfBuilder showcase(const std::vector<uint8_t>& png) {
    gltf::GltfBuilder g;
    const int positions = g.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", gltf::kFloat, false,
                                        R"("min":[0,0,0],"max":[1,1,0])");
    const int normals = g.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", gltf::kFloat);
    const int uvs = g.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1}, "VEC2", gltf::kFloat);
    const int colours = g.addAccessor(std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255}, "VEC4",
                                      gltf::kUnsignedByte, true);
    const int indices = g.addAccessor(std::vector<uint16_t>{0, 1, 2, 0}, "SCALAR", gltf::kUnsignedShort);
    // A sparse accessor: two of three positions replaced.
    const size_t sparseIndices = g.bin.append(std::vector<uint16_t>{0, 2});
    const size_t sparseValues = g.bin.append(std::vector<float>{0, 0, 0.5f, 0.5f, 1, 0});
    const int indexView = g.addView(sparseIndices, 4), valueView = g.addView(sparseValues, 24);
    const int sparse =
        g.addAccessorJson(0, gltf::kFloat, 3, "VEC3", false,
                          R"("sparse":{"count":2,"indices":{"bufferView":)" + std::to_string(indexView) +
                              R"(,"componentType":5123},"values":{"bufferView":)" + std::to_string(valueView) + "}}");
    const size_t pngOffset = g.bin.appendBytes(png.data(), png.size(), 4);
    const int pngView = g.addView(pngOffset, png.size());
    g.images = {R"({"bufferView":)" + std::to_string(pngView) + R"(,"mimeType":"image/png"})",
                R"({"uri":")" + gltf::dataUri(loader_test::kRedBlueJpeg, "image/jpeg") + R"("})"};
    g.samplers = {R"({"magFilter":9728,"minFilter":9987,"wrapS":33648,"wrapT":33071})"};
    g.textures = {R"({"source":0,"sampler":0})", R"({"source":1})"};
    const std::string transform =
        R"("extensions":{"KHR_texture_transform":{"offset":[0.5,0],"rotation":0.3,"scale":[2,2],"texCoord":0}})";
    g.materials = {
        R"({"name":"everything","pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.5,0.8],"baseColorTexture":{"index":1,)" +
            transform +
            R"(},"metallicFactor":0.5,"roughnessFactor":0.4,"metallicRoughnessTexture":{"index":0}},)"
            R"("normalTexture":{"index":0,"scale":0.7},"occlusionTexture":{"index":0,"strength":0.5},)"
            R"("emissiveTexture":{"index":1},"emissiveFactor":[0.1,0.1,0.1],"alphaMode":"MASK","alphaCutoff":0.4,)"
            R"("doubleSided":true,"extensions":{"KHR_materials_clearcoat":{"clearcoatFactor":0.5,"clearcoatTexture":{"index":0},)"
            R"("clearcoatRoughnessFactor":0.2,"clearcoatNormalTexture":{"index":0}},"KHR_materials_ior":{"ior":1.3},)"
            R"("KHR_materials_specular":{"specularFactor":0.8,"specularColorFactor":[1,0.9,0.8],"specularTexture":{"index":0}},)"
            R"("KHR_materials_transmission":{"transmissionFactor":0.5,"transmissionTexture":{"index":0}},)"
            R"("KHR_materials_volume":{"thicknessFactor":0.2,"attenuationDistance":2,"attenuationColor":[1,0.5,0.5]},)"
            R"("KHR_materials_emissive_strength":{"emissiveStrength":4}},"extras":{"reflective":true,"heightTexture":{"index":0,"scale":2}}})",
        R"({"name":"blended","alphaMode":"BLEND","extensions":{"KHR_materials_unlit":{}}})"};
    g.meshes = {R"({"primitives":[{"attributes":{"POSITION":)" + std::to_string(positions) + R"(,"NORMAL":)" +
                std::to_string(normals) + R"(,"TEXCOORD_0":)" + std::to_string(uvs) + R"(,"TEXCOORD_1":)" +
                std::to_string(uvs) + R"(,"COLOR_0":)" + std::to_string(colours) + R"(},"indices":)" +
                std::to_string(indices) +
                R"(,"material":0,"mode":4,)"
                R"("extensions":{"KHR_materials_variants":{"mappings":[{"material":1,"variants":[0]}]}}},)"
                R"({"attributes":{"POSITION":)" +
                std::to_string(sparse) + R"(},"mode":5,"material":1}]})"};
    g.cameras = {R"({"type":"perspective","perspective":{"yfov":0.8,"znear":0.1,"zfar":100,"aspectRatio":1.5}})",
                 R"({"type":"orthographic","orthographic":{"xmag":2,"ymag":1,"znear":0.1,"zfar":10}})"};
    g.nodes = {
        R"({"name":"root","children":[1,2,3],"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,-2,1]})",
        R"({"name":"mirror","mesh":0,"translation":[1,0,0],"rotation":[0,0.38268,0,0.92388],"scale":[1,-1,1],"extras":{"probeBox":{"min":[-5,-5,-5],"max":[5,5,5]}}})",
        R"({"name":"camera","camera":0,"translation":[0,0,5]})",
        R"({"name":"lamp","extensions":{"KHR_lights_punctual":{"light":1}},"translation":[0,3,0]})",
        R"({"name":"other","camera":1})"};
    g.scenes = {R"({"nodes":[0]})", R"({"nodes":[4]})"};
    g.extraMembers =
        R"("scene":0,"extensionsUsed":["KHR_texture_transform","KHR_materials_clearcoat","KHR_materials_ior",)"
        R"("KHR_materials_specular","KHR_materials_transmission","KHR_materials_volume","KHR_materials_emissive_strength",)"
        R"("KHR_materials_unlit","KHR_materials_variants","KHR_lights_punctual"],)"
        R"("extensions":{"KHR_materials_variants":{"variants":[{"name":"plain"}]},"KHR_lights_punctual":{"lights":[)"
        R"({"type":"directional","color":[1,1,0.9],"intensity":3},{"type":"spot","intensity":20,"range":10,)"
        R"("spot":{"innerConeAngle":0.2,"outerConeAngle":0.5}},{"type":"point","intensity":5}]}})";
    return g;
}

// The walker scene as a GLB: its JSON without the buffer's URI, its buffer as the BIN chunk.
void writeWalker(const fs::path& sourceDir, const fs::path& dir) {
    const std::vector<uint8_t> text = readBytes(sourceDir / "scenes/walker/walker.gltf");
    std::string json(text.begin(), text.end());
    const std::string uri = R"(,"uri":"walker.bin")";
    const size_t at = json.find(uri);
    if (at == std::string::npos) throw std::runtime_error("walker.gltf no longer names walker.bin");
    json.erase(at, uri.size());
    const std::vector<uint8_t> glb = gltf::encodeGlb(json, readBytes(sourceDir / "scenes/walker/walker.bin"));
    writeBytes(dir / "walker.glb", glb.data(), glb.size());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_fuzz_seeds DIR\n");
        return 2;
    }
    try {
        const fs::path dir = argv[1], source = REFLECT_SOURCE_DIR;
        fs::create_directories(dir);
        writeBoth(dir, "showcase", showcase(readBytes(source / "scenes/default/crate_occlusion.png")));
        writeBoth(dir, "skinned_bar", test::SkinnedBar{}.document());
        test::SkinnedBar bar;
        bar.jointType = gltf::kUnsignedShort;
        bar.weightType = gltf::kUnsignedByte;
        bar.secondSet = true;
        bar.shiftTarget = true;
        bar.inverseBindMatrices = false;
        writeBoth(dir, "skinned_bar_second_set", bar.document());
        writeBoth(dir, "morphed_quad", test::MorphedQuad{}.document());
        test::MorphedQuad quad;
        quad.animation = true;
        quad.interpolation = "CUBICSPLINE";
        quad.nodeWeights = {0.25f, 0.75f};
        writeBoth(dir, "morphed_quad_animated", quad.document());
        writeBoth(dir, "grid", test::plainGridDocument());
        writeBoth(dir, "grid_meshopt", test::meshoptDocument(true));
        writeBoth(dir, "grid_meshopt_unfiltered", test::meshoptDocument(false));
        for (const bool quantized : {false, true}) {
            const test::DracoGrid grid = test::encodeDracoGrid(quantized, dir);
            writeBoth(dir, quantized ? "grid_draco_quantized" : "grid_draco", test::dracoDocument(grid));
        }
        fs::remove(dir / "grid.drc");  // the encoder's output, now inside the documents
        writeWalker(source, dir);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_fuzz_seeds: %s\n", e.what());
        return 1;
    }
    return 0;
}
