#pragma once
// The Vulkan instance, the chosen physical device, the logical device and its
// one graphics queue. Everything else the engine creates is made from it and
// must be destroyed before it.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflect/vulkan/memory_allocator.h"

namespace engine {

struct ContextOptions {
    bool validation = false;                   // VK_LAYER_KHRONOS_validation + messenger
    bool synchronizationValidation = true;     // with validation: sync validation too
    bool printValidationMessages = true;       // to stderr, as they arrive
    int deviceIndex = -1;                      // -1: the best device (discrete > integrated > CPU)
    // Enabled besides the engine's own: a window needs VK_KHR_surface and its
    // platform's surface extension, and VK_KHR_swapchain on the device.
    std::vector<std::string> instanceExtensions;
    std::vector<std::string> deviceExtensions;
};

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    bool anisotropySupported() const { return anisotropy_; }
    std::string deviceName() const { return properties_.deviceName; }

    // Validation warnings and errors seen so far (best-practices advice and
    // info messages are not counted).
    uint32_t validationMessageCount() const { return validationMessages_.load(); }

    // Where buffers and images get their memory.
    MemoryAllocator& memoryAllocator() const { return *memoryAllocator_; }

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                         VkDebugUtilsMessageTypeFlagsEXT types,
                                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                         void* self);
    void createInstance(const ContextOptions& options);
    void pickPhysicalDevice(const ContextOptions& options);
    void createDevice(const ContextOptions& options);
    void destroy();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    std::unique_ptr<MemoryAllocator> memoryAllocator_;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    bool anisotropy_ = false;
    bool printMessages_ = true;
    std::atomic<uint32_t> validationMessages_{0};
};

}  // namespace engine
