#include "reflect/vulkan/resources.h"

#include <algorithm>

#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"

namespace engine {

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
               BufferLifetime lifetime)
    : device_(context.device()), allocator_(&context.memoryAllocator()), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer_));

    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device_, buffer_, &requirements);
    const VkMemoryPropertyFlags properties = hostVisible
        ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
        : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    try {
        memory_ = allocator_->allocate(requirements, properties, ResourceTiling::Linear,
                                       lifetime == BufferLifetime::Transient);
        VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_.memory, memory_.offset));
        if (hostVisible) mapped_ = memory_.mapped;
    } catch (...) {
        release();
        throw;
    }
}

Buffer::~Buffer() { release(); }

void Buffer::release() {
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    if (allocator_) allocator_->free(memory_);
    buffer_ = VK_NULL_HANDLE;
    memory_ = {};
    mapped_ = nullptr;
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        device_ = other.device_;
        allocator_ = other.allocator_;
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, {});
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
    }
    return *this;
}

GpuImage::GpuImage(const Context& context, const ImageDesc& desc)
    : device_(context.device()), allocator_(&context.memoryAllocator()), desc_(desc) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    const uint32_t layers = desc.cube ? 6u : std::max(1u, desc.layers);
    info.arrayLayers = layers;
    info.flags = (desc.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0) |
                 (desc.mutableFormat ? VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT : 0) |
                 (desc.extendedUsage ? VK_IMAGE_CREATE_EXTENDED_USAGE_BIT : 0);
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(device_, &info, nullptr, &image_));

    try {
        VkMemoryRequirements requirements;
        vkGetImageMemoryRequirements(device_, image_, &requirements);
        memory_ = allocator_->allocate(requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, ResourceTiling::Optimal);
        VK_CHECK(vkBindImageMemory(device_, image_, memory_.memory, memory_.offset));

        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image_;
        viewInfo.viewType = desc.cube           ? VK_IMAGE_VIEW_TYPE_CUBE
                            : desc.layers == 0 ? VK_IMAGE_VIEW_TYPE_2D
                                               : VK_IMAGE_VIEW_TYPE_2D_ARRAY;
        viewInfo.format = desc.format;
        viewInfo.subresourceRange = {desc.aspect, 0, desc.mipLevels, 0, layers};
        VkImageViewUsageCreateInfo viewUsage{VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO};
        viewUsage.usage = desc.usage & ~VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT);
        if (desc.extendedUsage) viewInfo.pNext = &viewUsage;
        view_ = createImageView(device_, viewInfo);
    } catch (...) {
        release();
        throw;
    }
}

GpuImage::~GpuImage() { release(); }

void GpuImage::release() {
    view_.reset();
    if (image_) vkDestroyImage(device_, image_, nullptr);
    if (allocator_) allocator_->free(memory_);
    image_ = VK_NULL_HANDLE;
    memory_ = {};
}

GpuImage& GpuImage::operator=(GpuImage&& other) noexcept {
    if (this != &other) {
        release();
        device_ = other.device_;
        allocator_ = other.allocator_;
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, {});
        view_ = std::move(other.view_);
        desc_ = other.desc_;
    }
    return *this;
}

}  // namespace engine
