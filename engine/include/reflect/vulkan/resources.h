#pragma once
// Move-only owners of Vulkan objects: the handles destroyed by a plain
// vkDestroyX call, a buffer, and an image with its view. Buffers and images
// take their memory from the context's MemoryAllocator. Each frees what it
// holds in its destructor.

#include <cstdint>
#include <utility>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/memory_allocator.h"

namespace engine {

class Context;

// Owns any handle destroyed by vkDestroyX(device, handle, nullptr).
template <typename Handle, void (*Destroy)(VkDevice, Handle, const VkAllocationCallbacks*)>
class DeviceObject {
public:
    DeviceObject() = default;
    DeviceObject(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
    ~DeviceObject() { reset(); }
    DeviceObject(DeviceObject&& other) noexcept { *this = std::move(other); }
    DeviceObject& operator=(DeviceObject&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = std::exchange(other.device_, VK_NULL_HANDLE);
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    Handle get() const { return handle_; }
    void reset() {
        if (handle_) Destroy(device_, handle_, nullptr);
        handle_ = VK_NULL_HANDLE;
    }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    Handle handle_ = VK_NULL_HANDLE;
};

using GpuSampler = DeviceObject<VkSampler, vkDestroySampler>;
using ShaderModule = DeviceObject<VkShaderModule, vkDestroyShaderModule>;
using Pipeline = DeviceObject<VkPipeline, vkDestroyPipeline>;
using PipelineLayout = DeviceObject<VkPipelineLayout, vkDestroyPipelineLayout>;
using DescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = DeviceObject<VkDescriptorPool, vkDestroyDescriptorPool>;
using CommandPool = DeviceObject<VkCommandPool, vkDestroyCommandPool>;
using Fence = DeviceObject<VkFence, vkDestroyFence>;
using Semaphore = DeviceObject<VkSemaphore, vkDestroySemaphore>;
using ImageView = DeviceObject<VkImageView, vkDestroyImageView>;
using QueryPool = DeviceObject<VkQueryPool, vkDestroyQueryPool>;

// A transient buffer (staging, a one-off readback) has memory of its own,
// freed with it; a lasting one may share a block with others.
enum class BufferLifetime { Lasting, Transient };

class Buffer {
public:
    Buffer() = default;
    // hostVisible: mapped for the buffer's lifetime (host-coherent memory).
    Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
           BufferLifetime lifetime = BufferLifetime::Lasting);
    ~Buffer();
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }
    const MemoryAllocation& memory() const { return memory_; }

private:
    void release();

    VkDevice device_ = VK_NULL_HANDLE;
    MemoryAllocator* allocator_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    MemoryAllocation memory_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

struct ImageDesc {
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    uint32_t width = 1, height = 1;
    uint32_t mipLevels = 1;
    bool cube = false;  // six layers, cube-compatible, viewed as a cube
    uint32_t layers = 0;  // not a cube: 0 is one layer viewed as a 2D image, N layers viewed as a 2D array
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    bool mutableFormat = false;  // views of other formats of its class (an sRGB image read as UNORM) may be made
    // With mutableFormat: `usage` may hold what only views of other formats
    // support (storage of an sRGB image written through a UNORM view); the
    // image's own view leaves out storage.
    bool extendedUsage = false;
};

class GpuImage {
public:
    GpuImage() = default;
    GpuImage(const Context& context, const ImageDesc& desc);
    ~GpuImage();
    GpuImage(GpuImage&& other) noexcept { *this = std::move(other); }
    GpuImage& operator=(GpuImage&& other) noexcept;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_.get(); }  // all mip levels (and faces, as a cube)
    const ImageDesc& desc() const { return desc_; }
    const MemoryAllocation& memory() const { return memory_; }

private:
    void release();

    VkDevice device_ = VK_NULL_HANDLE;
    MemoryAllocator* allocator_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    MemoryAllocation memory_;
    ImageView view_;
    ImageDesc desc_;
};

}  // namespace engine
