#include "scene/image_batch.h"

#include <algorithm>
#include <exception>
#include <numeric>
#include <system_error>
#include <chrono>
#include <cstdio>

namespace engine::gltf {

ImageBatch::ImageBatch(std::vector<ImageJob> jobs, uint32_t maxDimension)
    : jobs_(std::move(jobs)), order_(jobs_.size()), maxDimension_(maxDimension), images_(jobs_.size()),
      errors_(jobs_.size()) {
    std::iota(order_.begin(), order_.end(), size_t{0});
    std::stable_sort(order_.begin(), order_.end(),
                     [&](size_t a, size_t b) { return jobs_[a].encoded.size > jobs_[b].encoded.size; });
    // One thread per core, counting the caller's: it joins in once wait() is
    // called. More threads than cores make OpenImageIO's decoders much slower.
    const size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const size_t threads = std::min(jobs_.size(), cores - 1);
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

void ImageBatch::work() {
    for (size_t k = next_++; k < order_.size() && !cancelled_; k = next_++) {
        const size_t job = order_[k];
        try {
            auto t0 = std::chrono::steady_clock::now();
            images_[job] = decodeImage(jobs_[job].encoded, maxDimension_);
            fprintf(stderr, "  decode %zu %.1f ms\n", job, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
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
