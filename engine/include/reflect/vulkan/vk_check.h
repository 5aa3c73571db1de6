#pragma once
// VK_CHECK is active in every build: a failed call throws engine::Error with
// the VkResult, the expression and the place, and main() prints it.

#include <vulkan/vulkan.h>

namespace engine {

[[noreturn]] void throwVulkanError(VkResult result, const char* expression, const char* file, int line);
const char* vkResultName(VkResult result);

}  // namespace engine

#define VK_CHECK(expr)                                                              \
    do {                                                                            \
        VkResult vk_check_result_ = (expr);                                         \
        if (vk_check_result_ < 0)                                                   \
            ::engine::throwVulkanError(vk_check_result_, #expr, __FILE__, __LINE__); \
    } while (false)
