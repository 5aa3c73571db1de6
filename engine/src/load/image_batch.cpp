#include "load/image_batch.h"

#include <algorithm>
#include <exception>
#include <numeric>
#include <system_error>

namespace engine::gltf {

ImageBatch::ImageBatch(std::vector<ImageJob> jobs, uint32_t maxDimension, const Diagnostics& diag)
    : jobs_(std::move(jobs)), order_(jobs_.size()), images_(jobs_.size()), errors_(jobs_.size()) {
    readHeaders(maxDimension, diag);
    std::iota(order_.begin(), order_.end(), size_t{0});
    std::stable_sort(order_.begin(), order_.end(),
                     [&](size_t a, size_t b) { return jobs_[a].encoded.size > jobs_[b].encoded.size; });
    // One thread per core, counting the caller's, which joins in once it
    // calls wait(): more decoding threads than cores only add contention.
    const size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const size_t threads = std::min(jobs_.size(), cores - 1);
    // Reserved first, so that once a thread runs nothing but starting the
    // next one can throw (an exception here must not leave a thread joinable).
    workers_.reserve(threads);
    try {
        for (size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
    } catch (const std::system_error&) {
        // Fewer threads than asked for: wait() does the remaining jobs itself.
    }
}

ImageBatch::~ImageBatch() {
    cancelled_ = true;
    join();
}

void ImageBatch::readHeaders(uint32_t maxDimension, const Diagnostics& diag) {
    uint64_t total = 0;
    headers_.reserve(jobs_.size());
    for (const ImageJob& job : jobs_) {
        ImageHeader header;
        try {
            header = readImageHeader(job.encoded);
        } catch (const ImageDecodeError& e) {
            diag.fail(job.label + " " + e.what());
        }
        headers_.push_back(header);
        const std::string pixels = std::to_string(header.width) + "x" + std::to_string(header.height) + " pixels";
        if (header.width > maxDimension || header.height > maxDimension)
            diag.fail(job.label + " is " + pixels + ", more than the " + std::to_string(maxDimension) +
                      " allowed per side");
        if (job.encoded.size < header.leastEncodedBytes)
            diag.fail(job.label + " claims " + pixels + ", more than its " + std::to_string(job.encoded.size) +
                      " bytes can hold");
        total += uint64_t{header.width} * header.height * 4;
        if (total > kMaxDecodedBytes)
            diag.fail(job.label + " is " + pixels + ", which takes the file's decoded images past the " +
                      std::to_string(kMaxDecodedBytes >> 20) + " MiB allowed");
    }
}

void ImageBatch::work() {
    for (size_t k = next_++; k < order_.size() && !cancelled_; k = next_++) {
        const size_t job = order_[k];
        try {
            images_[job] = decodeImage(jobs_[job].encoded, headers_[job]);
            images_[job].name = jobs_[job].name;
        } catch (const std::exception& e) {
            errors_[job] = e.what();
        }
    }
}

void ImageBatch::join() {
    for (std::thread& worker : workers_)
        if (worker.joinable()) worker.join();
}

std::vector<Image> ImageBatch::wait(const Diagnostics& diag) {
    work();
    join();
    for (size_t i = 0; i < jobs_.size(); ++i)
        if (!errors_[i].empty()) diag.fail(jobs_[i].label + " " + errors_[i]);
    return std::move(images_);
}

}  // namespace engine::gltf
