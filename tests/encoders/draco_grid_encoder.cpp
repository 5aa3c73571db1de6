// Writes the analytic grid (analytic_grid.h) as Draco data, for the loader's
// Draco tests, and prints the counts and attribute ids a glTF file needs:
// "POINTS FACES POSITION_ID NORMAL_ID TEXCOORD_ID".
//   draco_grid_encoder quantized|lossless OUT
// A program of its own because libdraco carries its own tinygltf, which must
// not share a process with the loader's (see the Draco module's interface).
// "quantized": positions, normals and UVs quantised to 14, 10 and 12 bits,
// edgebreaker coding, as glTF exporters write it; "lossless": sequential
// coding of the floats as they are.

#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include "analytic_grid.h"

int main(int argc, char** argv) {
    if (argc != 3 || (std::strcmp(argv[1], "quantized") != 0 && std::strcmp(argv[1], "lossless") != 0)) {
        std::fprintf(stderr, "usage: draco_grid_encoder quantized|lossless OUT\n");
        return 2;
    }
    const bool quantized = std::strcmp(argv[1], "quantized") == 0;
    const std::vector<glm::vec3> corners = test::gridCorners();
    const std::vector<uint32_t> indices = test::gridIndices();
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(int(indices.size() / 3));
    const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int normal = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
    const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    for (size_t f = 0; f < indices.size() / 3; ++f) {
        glm::vec3 p[3], n[3];
        glm::vec2 t[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = corners[indices[f * 3 + k]];
            n[k] = test::gridNormalAt(p[k]);
            t[k] = test::gridUvAt(p[k]);
        }
        const draco::FaceIndex face{uint32_t(f)};
        builder.SetAttributeValuesForFace(position, face, &p[0], &p[1], &p[2]);
        builder.SetAttributeValuesForFace(normal, face, &n[0], &n[1], &n[2]);
        builder.SetAttributeValuesForFace(uv, face, &t[0], &t[1], &t[2]);
    }
    const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    if (quantized) {
        encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
        encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 10);
        encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 12);
    }
    encoder.SetEncodingMethod(quantized ? draco::MESH_EDGEBREAKER_ENCODING : draco::MESH_SEQUENTIAL_ENCODING);
    draco::EncoderBuffer buffer;
    if (const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer); !status.ok()) {
        std::fprintf(stderr, "draco_grid_encoder: %s\n", status.error_msg());
        return 1;
    }
    std::ofstream(argv[2], std::ios::binary).write(buffer.data(), std::streamsize(buffer.size()));
    // The counts a glTF file's accessors must give are those decoded.
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    auto decoded = draco::Decoder().DecodeMeshFromBuffer(&in);
    if (!decoded.ok()) return 1;
    std::printf("%u %u %u %u %u\n", decoded.value()->num_points(), decoded.value()->num_faces(),
                mesh->attribute(position)->unique_id(), mesh->attribute(normal)->unique_id(),
                mesh->attribute(uv)->unique_id());
    return 0;
}
