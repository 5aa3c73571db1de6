#include "reflect/vulkan/vk_check.h"

#include <filesystem>
#include <string>

#include "reflect/base/error.h"

namespace engine {

const char* vkResultName(VkResult result) {
    switch (result) {
#define RESULT_NAME(r) \
    case r: return #r;
        RESULT_NAME(VK_SUCCESS)
        RESULT_NAME(VK_NOT_READY)
        RESULT_NAME(VK_TIMEOUT)
        RESULT_NAME(VK_INCOMPLETE)
        RESULT_NAME(VK_SUBOPTIMAL_KHR)
        RESULT_NAME(VK_ERROR_OUT_OF_HOST_MEMORY)
        RESULT_NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        RESULT_NAME(VK_ERROR_INITIALIZATION_FAILED)
        RESULT_NAME(VK_ERROR_DEVICE_LOST)
        RESULT_NAME(VK_ERROR_MEMORY_MAP_FAILED)
        RESULT_NAME(VK_ERROR_LAYER_NOT_PRESENT)
        RESULT_NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
        RESULT_NAME(VK_ERROR_FEATURE_NOT_PRESENT)
        RESULT_NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
        RESULT_NAME(VK_ERROR_TOO_MANY_OBJECTS)
        RESULT_NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
        RESULT_NAME(VK_ERROR_FRAGMENTED_POOL)
        RESULT_NAME(VK_ERROR_OUT_OF_POOL_MEMORY)
        RESULT_NAME(VK_ERROR_SURFACE_LOST_KHR)
        RESULT_NAME(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        RESULT_NAME(VK_ERROR_OUT_OF_DATE_KHR)
#undef RESULT_NAME
        default: return "VK_ERROR_UNKNOWN";
    }
}

void throwVulkanError(VkResult result, const char* expression, const char* file, int line) {
    const std::string message = std::string("Vulkan call failed with ") + vkResultName(result) + ": " + expression +
                                " (" + std::filesystem::path(file).filename().string() + ":" + std::to_string(line) +
                                ")";
    if (result == VK_ERROR_DEVICE_LOST || result == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
        result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw TransientError(message);
    throw Error(message);
}

}  // namespace engine
