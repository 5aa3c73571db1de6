#pragma once
// Decodes a set of images on worker threads while the caller goes on building
// the rest of the scene, then helps with what is left. Every image's header is
// checked first, so oversized images fail before any pixel memory is taken.

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "load/diagnostics.h"
#include "load/image_decode.h"
#include "reflect/scene/scene.h"

namespace engine::gltf {

struct ImageJob {
    EncodedImage encoded;  // the bytes must stay alive until wait() returns
    std::vector<uint8_t> decodedUri;  // where `encoded` points for a data URI tinygltf does not read
    std::string label;     // "image 2 ('wood.png')", for messages
    std::string name;      // Image::name
};

class ImageBatch {
public:
    // All images decoded together: a few kilobytes of PNG can claim gigabytes.
    static constexpr uint64_t kMaxDecodedBytes = uint64_t{4} << 30;

    // Fails through diag when an image's header cannot be read, when a side
    // is longer than maxDimension, or when all images decoded would take
    // more than kMaxDecodedBytes; then starts decoding.
    ImageBatch(std::vector<ImageJob> jobs, uint32_t maxDimension, const Diagnostics& diag);
    ~ImageBatch();  // stops the workers without waiting for the remaining jobs
    ImageBatch(const ImageBatch&) = delete;
    ImageBatch& operator=(const ImageBatch&) = delete;

    // The decoded images in job order; the first failure (in job order) fails
    // through diag.
    std::vector<Image> wait(const Diagnostics& diag);

private:
    void readHeaders(uint32_t maxDimension, const Diagnostics& diag);
    void work();
    void join();

    std::vector<ImageJob> jobs_;
    std::vector<ImageHeader> headers_;
    std::vector<size_t> order_;  // largest first, so the last job to start is short
    std::vector<Image> images_;
    std::vector<std::string> errors_;
    std::atomic<size_t> next_{0};
    std::atomic<bool> cancelled_{false};
    std::vector<std::thread> workers_;
};

}  // namespace engine::gltf
