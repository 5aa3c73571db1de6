#include "reflect/vulkan/context.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "reflect/base/error.h"
#include "reflect/vulkan/vk_check.h"
#include "vulkan/leak_report_modules.h"

namespace engine {
namespace {

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

int deviceTypeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

// The graphics queue family of a device that can run this renderer, or -1.
int usableQueueFamily(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion < VK_API_VERSION_1_3) return -1;

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!features13.dynamicRendering || !features13.synchronization2 || !features13.maintenance4 ||
        !features.features.shaderClipDistance)
        return -1;

    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &familyCount, families.data());
    for (uint32_t i = 0; i < familyCount; ++i)
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return int(i);
    return -1;
}

}  // namespace

Context::Context(const ContextOptions& options) : printMessages_(options.printValidationMessages) {
    try {
        createInstance(options);
        pickPhysicalDevice(options);
        createDevice(options);
    } catch (...) {
        destroy();
        throw;
    }
}

Context::~Context() { destroy(); }

void Context::destroy() {
    memoryAllocator_.reset();
    if (device_) vkDestroyDevice(device_, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    device_ = VK_NULL_HANDLE;
    messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                       VkDebugUtilsMessageTypeFlagsEXT types,
                                                       const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                       void* user) {
    auto* self = static_cast<Context*>(user);
    bool counted = (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) &&
                   !(types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT);
    if (counted) ++self->validationMessages_;
    if (self->printMessages_ && counted) std::fprintf(stderr, "validation: %s\n", data->pMessage);
    return VK_FALSE;
}

void Context::createInstance(const ContextOptions& options) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "reflect";
    app.pEngineName = "reflect";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions;
    std::vector<const char*> layers;
    const char* validationLayer = "VK_LAYER_KHRONOS_validation";
    if (options.validation) {
        if (!hasLayer(validationLayer))
            throw Error("validation was asked for, but VK_LAYER_KHRONOS_validation is not installed "
                        "(Debian: vulkan-validationlayers)");
        layers.push_back(validationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    for (const std::string& name : options.instanceExtensions) extensions.push_back(name.c_str());

    VkValidationFeatureEnableEXT syncValidation = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT validationFeatures{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    validationFeatures.enabledValidationFeatureCount = 1;
    validationFeatures.pEnabledValidationFeatures = &syncValidation;

    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = &Context::onDebugMessage;
    messengerInfo.pUserData = this;
    if (options.validation && options.synchronizationValidation) messengerInfo.pNext = &validationFeatures;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = options.validation ? &messengerInfo : nullptr;  // also covers instance creation itself
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error("no Vulkan 1.3 driver found (on a machine without a GPU, install Mesa's lavapipe: "
                    "mesa-vulkan-drivers)");
    VK_CHECK(result);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) throw Error("the validation layer offers no debug messenger (VK_EXT_debug_utils)");
        messengerInfo.pNext = nullptr;
        VK_CHECK(create(instance_, &messengerInfo, nullptr, &messenger_));
    }
}

void Context::pickPhysicalDevice(const ContextOptions& options) {
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
    if (devices.empty()) throw Error("no Vulkan device found (install mesa-vulkan-drivers for lavapipe)");

    if (options.deviceIndex >= 0) {
        if (options.deviceIndex >= int(devices.size()))
            throw Error("device " + std::to_string(options.deviceIndex) + " does not exist (" +
                        std::to_string(devices.size()) + " found)");
        int family = usableQueueFamily(devices[options.deviceIndex]);
        if (family < 0)
            throw Error("device " + std::to_string(options.deviceIndex) +
                        " lacks Vulkan 1.3 with dynamic rendering, synchronization2 and clip distances");
        physicalDevice_ = devices[options.deviceIndex];
        queueFamily_ = uint32_t(family);
    } else {
        int bestRank = 1 << 30;
        for (VkPhysicalDevice device : devices) {
            int family = usableQueueFamily(device);
            if (family < 0) continue;
            VkPhysicalDeviceProperties props;
            vkGetPhysicalDeviceProperties(device, &props);
            if (deviceTypeRank(props.deviceType) < bestRank) {
                bestRank = deviceTypeRank(props.deviceType);
                physicalDevice_ = device;
                queueFamily_ = uint32_t(family);
            }
        }
        if (!physicalDevice_)
            throw Error(
                "no Vulkan device offers Vulkan 1.3 with dynamic rendering, synchronization2 and clip distances");
    }
    vkGetPhysicalDeviceProperties(physicalDevice_, &properties_);
}

void Context::createDevice(const ContextOptions& options) {
    VkPhysicalDeviceFeatures supported;
    vkGetPhysicalDeviceFeatures(physicalDevice_, &supported);
    anisotropy_ = supported.samplerAnisotropy;

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // Every Vulkan 1.3 device has it; glslang writes a compute shader's
    // local size as LocalSizeId for Vulkan 1.3, which needs it.
    features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    // The mesh vertex shader cuts a paraboloid capture at its hemisphere.
    features.features.shaderClipDistance = VK_TRUE;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    std::vector<const char*> extensions;
    for (const std::string& name : options.deviceExtensions) extensions.push_back(name.c_str());
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateDevice(physicalDevice_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    keepLoadedModulesForLeakReports();  // the driver and layers are loaded by now

    VkPhysicalDeviceMemoryProperties memoryProperties;
    vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties);
    memoryAllocator_ = std::make_unique<MemoryAllocator>(device_, memoryProperties);
}

}  // namespace engine
